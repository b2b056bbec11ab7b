<script setup lang="ts">
import { computed } from "vue";
import { formatNumber } from "../model/units";
import { useI18n } from "vue-i18n";
import NumberField from "../components/common/NumberField.vue";
import { MATERIAL_KEYS, MATERIALS } from "../model/catalog";
import { framePlateMass } from "../model/preview";
import { state } from "../stores/experiment";

const { locale } = useI18n();
const mass = computed(() => framePlateMass(state.doc));
</script>

<template>
  <section class="step">
    <label
      >{{ $t("frame.material") }}
      <select v-model="state.doc.frame.material" data-testid="field-frame-material">
        <option v-for="m in MATERIAL_KEYS" :key="m" :value="m">
          {{ locale === "en" ? MATERIALS[m].en : MATERIALS[m].zh }} ({{ MATERIALS[m].density_kg_m3 }} kg/m³)
        </option>
      </select>
    </label>
    <NumberField v-model="state.doc.frame.length_mm" field="frame.length_mm" />
    <NumberField v-model="state.doc.frame.width_mm" field="frame.width_mm" />
    <p class="muted">{{ $t("frame.thickness") }}</p>
    <p class="live" data-testid="live-plate-mass">{{ $t("frame.plateMass") }}: {{ formatNumber(mass) }} kg</p>
  </section>
</template>
