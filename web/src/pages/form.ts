// Server refusals shown on a form: each error next to its field (by `field`), the rest above the
// form, in the user's language.
import { computed, ref, type Ref } from "vue";
import { useI18n } from "vue-i18n";
import { ApiError } from "../api/client";

export interface Shown {
  field: string;
  message: string;
  message_en: string;
}

/** Split a failure into field errors and a general one. */
export function failureOf(e: unknown): Shown[] {
  if (e instanceof ApiError) {
    if (e.errors.length)
      return e.errors.map((x) => ({ field: x.field ?? "", message: x.message, message_en: x.message_en }));
    return [{ field: "", message: e.message, message_en: e.message_en }];
  }
  return [{ field: "", message: `请求失败：${String(e)}`, message_en: `The request failed: ${String(e)}` }];
}

/** The errors of a form with these fields (a getter when they change with the route). */
export function useFormErrors(fields: string[] | (() => string[])) {
  const has = (f: string) => (typeof fields === "function" ? fields() : fields).includes(f);
  const { locale } = useI18n();
  const errors: Ref<Shown[]> = ref([]);
  const text = (m: Shown) => (locale.value === "en" ? m.message_en : m.message);
  const of = (field: string) => errors.value.filter((e) => e.field === field).map(text);
  // an error of a field the form does not have (or of none) is shown above the form
  const general = computed(() => errors.value.filter((e) => !has(e.field)).map(text));
  return { errors, of, general, set: (e: unknown) => (errors.value = failureOf(e)), clear: () => (errors.value = []) };
}
