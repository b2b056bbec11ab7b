<script setup lang="ts">
// Joining a class: enrolling with the class's join code (a new account), or claiming the account a
// teacher's roster import made (with its one-time claim code). One form; the route says which.
import { computed, reactive, ref } from "vue";
import { navigate, route } from "../router";
import { claim, enrol, session } from "../stores/session";
import { useFormErrors } from "./form";

type Kind = "enrol" | "claim";
type Key = "join_code" | "student_number" | "name" | "claim_code" | "password";

const LABELS: Record<Key, string> = {
  join_code: "acc.joinCode",
  student_number: "acc.studentNumber",
  name: "acc.name",
  claim_code: "acc.claimCode",
  password: "acc.newPassword",
};
const FORMS: Record<Kind, { fields: Key[]; send: (v: Record<Key, string>) => Promise<unknown> }> = {
  enrol: {
    fields: ["join_code", "student_number", "name", "password"],
    send: (v) =>
      enrol({ join_code: v.join_code, student_number: v.student_number, name: v.name, password: v.password }),
  },
  claim: {
    fields: ["join_code", "student_number", "claim_code", "password"],
    send: (v) =>
      claim({
        join_code: v.join_code,
        student_number: v.student_number,
        claim_code: v.claim_code,
        password: v.password,
      }),
  },
};

const kind = computed<Kind>(() => (route.value.name === "claim" ? "claim" : "enrol"));
const fields = computed(() => FORMS[kind.value].fields);
const form = reactive<Record<Key, string>>({
  join_code: route.value.name === "enrol" || route.value.name === "claim" ? (route.value.code ?? "") : "",
  student_number: "",
  name: "",
  claim_code: "",
  password: "",
});
const busy = ref(false);
const errs = useFormErrors(() => fields.value);
const done = ref("");

async function submit() {
  if (busy.value) return;
  busy.value = true;
  errs.clear();
  try {
    // everything but the password is sent trimmed
    const v = Object.fromEntries(Object.entries(form).map(([k, x]) => [k, k === "password" ? x : x.trim()])) as Record<
      Key,
      string
    >;
    await FORMS[kind.value].send(v);
    done.value = session.user?.username ?? "";
  } catch (e) {
    errs.set(e);
  } finally {
    busy.value = false;
  }
}
</script>

<template>
  <main class="account-page" :data-testid="`${kind}-page`">
    <h2>{{ $t(`acc.${kind}`) }}</h2>
    <p class="muted">{{ $t(`acc.${kind}Intro`) }}</p>
    <template v-if="done">
      <p class="banner" :data-testid="`${kind}-done`">{{ $t("acc.yourUsername", { username: done }) }}</p>
      <button type="button" class="primary" data-testid="btn-start" @click="navigate({ name: 'home' })">
        {{ $t("intro.start") }}
      </button>
    </template>
    <form v-else @submit.prevent="submit">
      <label v-for="f in fields" :key="f" class="field" :class="{ invalid: errs.of(f).length }">
        {{ $t(LABELS[f]) }}
        <input
          v-model="form[f]"
          :type="f === 'password' ? 'password' : 'text'"
          :autocomplete="f === 'password' ? 'new-password' : 'off'"
          :data-testid="`${kind}-${f}`"
          :aria-invalid="errs.of(f).length > 0"
        />
        <small v-for="m in errs.of(f)" :key="m" class="error" role="alert" :data-testid="`${kind}-error-${f}`">{{
          m
        }}</small>
      </label>
      <p v-for="m in errs.general.value" :key="m" class="error" role="alert" :data-testid="`${kind}-error`">
        {{ m }}
      </p>
      <button type="submit" class="primary" :disabled="busy" :data-testid="`${kind}-submit`">
        {{ $t(kind === "claim" ? "acc.submitClaim" : "acc.submitEnrol") }}
      </button>
    </form>
    <p v-if="kind === 'enrol'" class="muted">
      <a href="/claim" data-testid="to-claim" @click.prevent="navigate({ name: 'claim' })">{{ $t("acc.claim") }}</a>
    </p>
  </main>
</template>
