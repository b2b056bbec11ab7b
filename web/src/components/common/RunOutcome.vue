<script setup lang="ts">
// Why a run stopped: the phase, the time and where the ZMP left the polygon (or the leg that
// could not follow the plan), with the way back.
import { computed } from "vue";
import type { ResultDoc } from "../../model/result";
import { formatNumber } from "../../model/units";
import { goBackAfterRun } from "../../stores/experiment";

const props = defineProps<{ result: ResultDoc; reminder?: boolean }>();
const fe = computed(() => props.result.summary.first_exit);
const un = computed(() => props.result.summary.unreachable);
const f = (v: number | null | undefined, d = 2) => formatNumber(v, { decimals: d });
</script>

<template>
  <div class="outcome bad" :data-testid="reminder ? 'stop-reminder' : 'run-outcome'" role="alert">
    <p v-if="result.status === 'fell' && fe && fe.reason === 'zmp_outside'" data-testid="fall-reason">
      {{ $t("result.fell", { phase: fe.phase_label, t: f(fe.t_s), x: f(fe.zmp_mm?.[0], 1), y: f(fe.zmp_mm?.[1], 1), m: f(fe.margin_mm, 3) }) }}
    </p>
    <p v-else-if="result.status === 'fell' && fe" data-testid="fall-reason">{{ $t("result.liftOff", { phase: fe.phase_label, t: f(fe.t_s) }) }}</p>
    <p v-else-if="un" data-testid="unreachable-reason">
      {{ $t("result.unreachable", { leg: un.leg, phase: un.phase_label, t: f(un.t_s), reason: $t(`result.${un.reason}`), l: f(un.hip_foot_distance_mm, 1) }) }}
    </p>
    <p>{{ $t("result.noGrade") }} {{ $t("result.kept") }}</p>
    <template v-if="reminder" />
    <button v-else-if="result.status === 'fell'" type="button" class="primary" data-testid="btn-back-instruments" @click="goBackAfterRun">
      {{ $t("result.backInstruments") }}
    </button>
    <button v-else type="button" class="primary" data-testid="btn-back-geometry" @click="goBackAfterRun">{{ $t("result.backGeometry") }}</button>
  </div>
</template>
