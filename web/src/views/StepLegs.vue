<script setup lang="ts">
import { computed } from "vue";
import { formatNumber } from "../model/units";
import { useI18n } from "vue-i18n";
import NumberField from "../components/common/NumberField.vue";
import SectionDrawing from "../components/steps/SectionDrawing.vue";
import { MATERIAL_KEYS, MATERIALS, SECTION_PARAMS, SECTION_TYPES, type SectionType } from "../model/catalog";
import { massPreview } from "../model/preview";
import { errorMap, state } from "../stores/experiment";

const { locale } = useI18n();
const params = computed(() => SECTION_PARAMS[state.doc.legs.section.type]);
function setType(t: SectionType) {
  const sec: Record<string, number | string> = { type: t };
  for (const [k, v] of SECTION_PARAMS[t]) sec[k] = v;
  state.doc.legs.section = sec as typeof state.doc.legs.section;
}
const m = computed(() => massPreview(state.doc));
// an invalid section (e.g. a hollow one whose inner size is not smaller than its outer) has no area
// and no masses: the preview shows none rather than numbers of a section that cannot exist
const sectionBad = computed(() => Object.keys(errorMap.value).some((k) => k.startsWith("legs.section")));
const legsBad = computed(
  () => sectionBad.value || Object.keys(errorMap.value).some((k) => k === "legs.L1_mm" || k === "legs.L2_mm"),
);
const fmt = (v: number, d?: number) => formatNumber(v, d === undefined ? {} : { decimals: d });
</script>

<template>
  <section class="step two-col">
    <div>
      <label
        >{{ $t("legs.material") }}
        <select v-model="state.doc.legs.material" data-testid="field-legs-material">
          <option v-for="k in MATERIAL_KEYS" :key="k" :value="k">
            {{ locale === "en" ? MATERIALS[k].en : MATERIALS[k].zh }} ({{ MATERIALS[k].density_kg_m3 }} kg/m³)
          </option>
        </select>
      </label>
      <fieldset>
        <legend>{{ $t("legs.section") }}</legend>
        <label v-for="t in SECTION_TYPES" :key="t" class="choice">
          <input
            type="radio"
            name="section"
            :checked="state.doc.legs.section.type === t"
            :data-testid="`section-${t}`"
            @change="setType(t)"
          />
          {{ $t(`legs.${t}`) }}
        </label>
      </fieldset>
      <NumberField
        v-for="[p] in params"
        :key="p"
        v-model="state.doc.legs.section[p] as number"
        :field="`legs.section.${p}`"
      />
      <NumberField v-model="state.doc.legs.L1_mm" field="legs.L1_mm" />
      <NumberField v-model="state.doc.legs.L2_mm" field="legs.L2_mm" />
    </div>
    <div>
      <SectionDrawing :section="state.doc.legs.section" />
      <p v-if="sectionBad" class="error" data-testid="section-invalid">{{ $t("legs.invalidSection") }}</p>
      <p class="muted">{{ $t("legs.scale") }}</p>
      <table class="live" data-testid="live-leg-masses">
        <tr>
          <th>{{ $t("legs.area") }}</th>
          <td data-testid="live-area">{{ sectionBad ? "—" : `${fmt(m.area_mm2, 1)} mm²` }}</td>
        </tr>
        <tr>
          <th>{{ $t("legs.thigh") }}</th>
          <td data-testid="live-thigh-mass">{{ legsBad ? "—" : `${fmt(m.thigh)} kg` }}</td>
        </tr>
        <tr>
          <th>{{ $t("legs.shank") }}</th>
          <td data-testid="live-shank-mass">{{ legsBad ? "—" : `${fmt(m.shank)} kg` }}</td>
        </tr>
        <tr>
          <th>{{ $t("legs.total") }}</th>
          <td data-testid="live-total-mass">{{ legsBad ? "—" : `${fmt(m.total)} kg` }}</td>
        </tr>
      </table>
    </div>
  </section>
</template>
