<script setup lang="ts">
import WalkSlot from "../components/common/WalkSlot.vue";
import { state } from "../stores/experiment";
const f = (v: number | null | undefined, d = 1) => (v === null || v === undefined ? "—" : v.toFixed(d));
</script>

<template>
  <section class="step" v-if="state.result">
    <WalkSlot :result="state.result" :design="state.doc" mode="walk" />
    <h3>{{ $t("walk.plan") }}</h3>
    <table data-testid="plan-table">
      <thead>
        <tr>
          <th>{{ $t("walk.stage") }}</th><th>{{ $t("walk.target") }} [mm]</th><th>{{ $t("walk.smax") }} [mm]</th>
          <th>{{ $t("walk.step") }} [mm]</th><th>{{ $t("walk.incircle") }} [mm]</th><th>{{ $t("walk.msu") }} [mm]</th><th>{{ $t("walk.msw") }} [mm]</th>
        </tr>
      </thead>
      <tbody>
        <tr v-for="s in state.result.summary.stages" :key="s.index">
          <td>{{ s.index }} {{ s.name }}</td>
          <td>({{ s.body_target_mm.map((v) => f(v)).join(", ") }})</td>
          <td>{{ f(s.s_max_mm) }}</td>
          <td>{{ f(s.step_length_mm) }}</td>
          <td>{{ f(s.incircle_radius_mm) }}</td>
          <td>{{ f(s.mean_margin_support_mm) }}</td>
          <td>{{ f(s.mean_margin_swing_mm) }}</td>
        </tr>
      </tbody>
    </table>
  </section>
</template>
