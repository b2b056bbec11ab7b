import { createI18n } from "vue-i18n";
import en from "./en";
import zh from "./zh-CN";

export type Locale = "zh-CN" | "en";
export const LOCALES: Locale[] = ["zh-CN", "en"];

export const messages = { "zh-CN": zh, en };

export function makeI18n(locale: Locale = "zh-CN") {
  return createI18n({ legacy: false, locale, fallbackLocale: "zh-CN", messages });
}
