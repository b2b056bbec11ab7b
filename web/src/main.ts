import "katex/dist/katex.min.css";
import { createApp, defineAsyncComponent } from "vue";
import App from "./App.vue";
import { makeI18n, type Locale } from "./i18n";
import "./style.css";

const params = new URLSearchParams(location.search);
const lang = params.get("lang");
// the teacher's page: /?teacher or /#/teacher (its own chunk)
const teacher = params.has("teacher") || location.hash === "#/teacher";
const Root = teacher ? defineAsyncComponent(() => import("./teacher/TeacherApp.vue")) : App;
createApp(Root).use(makeI18n(lang === "en" ? "en" : ("zh-CN" as Locale))).mount("#app");
