<script setup lang="ts">
// The page frame: title, who is logged in, the language switch; the page of the current route.
import { computed, defineAsyncComponent, onMounted, watch, watchEffect, type Component } from "vue";
import { useI18n } from "vue-i18n";
import App from "./App.vue";
import LanguageSwitch from "./components/common/LanguageSwitch.vue";
import LoginPage from "./pages/LoginPage.vue";
import JoinPage from "./pages/JoinPage.vue";
import MyAttempts from "./pages/MyAttempts.vue";
import { formatRoute, navigate, route, type Route } from "./router";
import { loadSession, logout, session } from "./stores/session";
import { newExperiment, state } from "./stores/experiment";
import { stepNumber } from "./model/steps";

// the teacher's and the admin's pages are their own chunks
const TeacherClasses = defineAsyncComponent(() => import("./teacher/ClassesPage.vue"));
const TeacherClass = defineAsyncComponent(() => import("./teacher/ClassPage.vue"));
const TeacherAttempt = defineAsyncComponent(() => import("./teacher/AttemptPage.vue"));
const AdminPage = defineAsyncComponent(() => import("./admin/AdminPage.vue"));

const { t } = useI18n();
const PAGES: Partial<Record<Route["name"], Component>> = {
  home: App,
  attempt: App,
  login: LoginPage,
  enrol: JoinPage,
  claim: JoinPage,
  mine: MyAttempts,
  teacher: TeacherClasses,
  teacherClass: TeacherClass,
  teacherAttempt: TeacherAttempt,
  admin: AdminPage,
};
const page = computed(() => PAGES[route.value.name]);
// the document's title in the user's language, with the step of the experiment (WCAG 2.4.2)
watchEffect(() => {
  const base = t("app.title");
  const r = route.value.name;
  const s = state.steps.current;
  document.title = r === "home" || r === "attempt" ? `${stepNumber(s)}. ${t(`steps.${s}`)} · ${base}` : base;
});
const user = computed(() => session.user);
const staff = computed(() => user.value?.role === "teacher" || user.value?.role === "admin");

/** The logged-in student's identity fills the introduction (their attempts belong to their class). */
function adoptStudent() {
  const u = session.user;
  if (u?.role === "student" && !state.attempt) {
    state.student = { name: u.display_name, number: u.student_number ?? "" };
    state.enrolledClass = u.class_code ?? null;
  } else if (!u && !state.attempt) state.enrolledClass = null;
}
watch(() => session.user, adoptStudent);
onMounted(async () => {
  await loadSession();
  adoptStudent();
});

async function doLogout() {
  await logout();
  newExperiment();
  navigate({ name: "home" });
}
const href = (r: Route) => formatRoute(r);
/** The skip link (WCAG 2.4.1): past the header and the step bar to the page's <main>. */
function skipToMain(e: Event) {
  e.preventDefault();
  const main = document.querySelector("main");
  if (!main) return;
  main.setAttribute("tabindex", "-1");
  main.focus();
}
function go(e: MouseEvent, r: Route) {
  e.preventDefault();
  if (r.name === "home" && route.value.name === "attempt") newExperiment();
  navigate(r);
}
</script>

<template>
  <a class="skip-link no-print" href="#" data-testid="skip-link" @click="skipToMain">{{ $t("app.skip") }}</a>
  <header class="top no-print">
    <div>
      <h1>{{ $t("app.title") }}</h1>
      <small class="muted">{{ $t("app.subtitle") }}</small>
    </div>
    <nav class="account" data-testid="account-nav">
      <a :href="href({ name: 'home' })" data-testid="nav-home" @click="go($event, { name: 'home' })">{{
        $t("acc.home")
      }}</a>
      <template v-if="user">
        <a
          v-if="user.role === 'student'"
          :href="href({ name: 'mine' })"
          data-testid="nav-mine"
          @click="go($event, { name: 'mine' })"
          >{{ $t("acc.myAttempts") }}</a
        >
        <a
          v-if="staff"
          :href="href({ name: 'teacher' })"
          data-testid="nav-teacher"
          @click="go($event, { name: 'teacher' })"
          >{{ $t("teacher.myClasses") }}</a
        >
        <a
          v-if="user.role === 'admin'"
          :href="href({ name: 'admin' })"
          data-testid="nav-admin"
          @click="go($event, { name: 'admin' })"
          >{{ $t("admin.title") }}</a
        >
        <span data-testid="user-name">{{
          t("acc.loggedInAs", { name: user.display_name, role: t(`acc.roles.${user.role}`) })
        }}</span>
        <button type="button" data-testid="btn-logout" @click="doLogout">{{ $t("acc.logout") }}</button>
      </template>
      <template v-else-if="session.checked">
        <a :href="href({ name: 'mine' })" data-testid="nav-mine" @click="go($event, { name: 'mine' })">{{
          $t("acc.guestAttempts")
        }}</a>
        <a :href="href({ name: 'login' })" data-testid="nav-login" @click="go($event, { name: 'login' })">{{
          $t("acc.login")
        }}</a>
        <a :href="href({ name: 'enrol' })" data-testid="nav-enrol" @click="go($event, { name: 'enrol' })">{{
          $t("acc.enrol")
        }}</a>
      </template>
    </nav>
    <LanguageSwitch />
  </header>
  <component :is="page" v-if="page" />
  <main v-else>
    <p data-testid="not-found">{{ $t("acc.notFoundPage", { path: route.name === "notFound" ? route.path : "" }) }}</p>
    <a :href="href({ name: 'home' })" @click="go($event, { name: 'home' })">{{ $t("acc.home") }}</a>
  </main>
</template>
