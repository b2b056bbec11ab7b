<script setup lang="ts">
// A logged-in student's attempts (in progress, finished, abandoned), newest first; and the guest
// attempts this browser keeps a token for.
import { onMounted, ref } from "vue";
import * as API from "../api";
import * as Acc from "../api/accounts";
import { guestAttempts, loadAttemptToken } from "../model/resume";
import { navigate } from "../router";
import { newExperiment } from "../stores/experiment";
import { session } from "../stores/session";
import { useFormErrors } from "./form";

const rows = ref<Acc.AttemptSummary[]>([]);
const loaded = ref(false);
const errs = useFormErrors([]);

async function load() {
  errs.clear();
  try {
    if (session.user?.role === "student") rows.value = await Acc.myAttempts();
    else {
      // a guest: the attempts whose token this browser kept (unknown or refused ones are left out)
      const found = await Promise.all(
        guestAttempts(localStorage).map((id) =>
          API.getAttempt({ id, token: loadAttemptToken(localStorage, id) }).catch(() => null),
        ),
      );
      rows.value = found.filter((a): a is API.AttemptState => a !== null);
    }
  } catch (e) {
    errs.set(e);
  } finally {
    loaded.value = true;
  }
}
onMounted(load);

function open(a: Acc.AttemptSummary) {
  navigate({ name: "attempt", id: a.attempt_id, step: Math.min(Math.max(a.next_step, 1), 13) });
}
function start() {
  newExperiment();
  navigate({ name: "home" });
}
const when = (iso: string) => new Date(iso).toLocaleString();
</script>

<template>
  <main data-testid="my-attempts">
    <h2>{{ session.user?.role === "student" ? $t("acc.myAttempts") : $t("acc.guestAttempts") }}</h2>
    <p v-for="m in errs.general.value" :key="m" class="error" role="alert">{{ m }}</p>
    <p v-if="loaded && !rows.length" class="muted" data-testid="no-attempts">{{ $t("acc.noAttempts") }}</p>
    <table v-if="rows.length" class="grid" data-testid="attempts-table">
      <thead>
        <tr>
          <th>{{ $t("acc.created") }}</th>
          <th>{{ $t("acc.attemptStatus") }}</th>
          <th>{{ $t("acc.step") }}</th>
          <th>{{ $t("acc.grade") }}</th>
          <th></th>
        </tr>
      </thead>
      <tbody>
        <tr v-for="a in rows" :key="a.attempt_id" :data-testid="`attempt-row-${a.attempt_id}`">
          <td>{{ when(a.created_at) }}</td>
          <td :data-testid="`attempt-status-${a.attempt_id}`">{{ $t(`acc.status.${a.status}`) }}</td>
          <td>{{ $t("acc.stepOf", { n: Math.min(a.next_step, 13) }) }}</td>
          <td>{{ a.grade === null ? (a.status === "finished" ? $t("acc.notReleased") : "–") : a.grade }}</td>
          <td>
            <button type="button" :data-testid="`open-attempt-${a.attempt_id}`" @click="open(a)">
              {{ $t("acc.open") }}
            </button>
          </td>
        </tr>
      </tbody>
    </table>
    <p class="muted">{{ $t("acc.newAttemptWarn") }}</p>
    <button type="button" class="primary" data-testid="btn-new-attempt" @click="start">
      {{ $t("acc.newAttempt") }}
    </button>
  </main>
</template>
