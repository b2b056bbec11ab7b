<script setup lang="ts">
import NumberField from "../components/common/NumberField.vue";
import { GRAVITY, GRAVITY_ENVS } from "../model/catalog";
import { state } from "../stores/experiment";

function setEnv(env: (typeof GRAVITY_ENVS)[number]) {
  state.doc.gravity =
    env === "custom" ? { environment: "custom", g_mps2: state.doc.gravity.g_mps2 ?? 1.62 } : { environment: env };
}
</script>

<template>
  <section class="step">
    <fieldset>
      <legend>{{ $t("env.gravity") }}</legend>
      <label v-for="e in GRAVITY_ENVS" :key="e" class="choice">
        <input
          type="radio"
          name="gravity"
          :checked="state.doc.gravity.environment === e"
          :data-testid="`gravity-${e}`"
          @change="setEnv(e)"
        />
        {{ $t(`env.${e}`) }}<span v-if="e !== 'custom'" class="muted"> · g = {{ GRAVITY[e] }} m/s²</span>
      </label>
    </fieldset>
    <NumberField
      v-if="state.doc.gravity.environment === 'custom'"
      v-model="state.doc.gravity.g_mps2 as number"
      field="gravity.g_mps2"
    />
    <NumberField v-model="state.doc.slope_deg" field="slope_deg" />
    <svg viewBox="0 0 300 120" width="300" :aria-label="`${$t('env.slope')} = ${state.doc.slope_deg}°`" role="img">
      <polygon
        :points="`0,110 300,110 300,${110 - 300 * Math.tan(((Number.isFinite(state.doc.slope_deg) ? Math.min(30, Math.max(0, state.doc.slope_deg)) : 0) * Math.PI) / 180)}`"
        fill="#d6d3d1"
      />
      <text x="10" y="100" font-size="12">θ = {{ state.doc.slope_deg }}°</text>
    </svg>
  </section>
</template>
