<script setup lang="ts">
import { stripSpecRefs } from "../../model/studentText";
// A numeric input validated as typed: the range is shown, the error sits next to the field.
import { computed } from "vue";
import { useI18n } from "vue-i18n";
import { errorMap, state } from "../../stores/experiment";
import { rangeOf, rangeText } from "../../model/validate";
import { UNITS, type UnitKey } from "../../model/units";

const props = defineProps<{ field: string; label: string; unit: UnitKey; step?: number; readonly?: boolean; placeholder?: string }>();
const model = defineModel<number | null>({ required: true });
const { locale } = useI18n();
const range = computed(() => rangeOf(props.field, state.doc));
const errors = computed(() => errorMap.value[props.field] ?? []);
const id = computed(() => `f-${props.field.replace(/\./g, "-")}`);
const tid = computed(() => props.field.replace(/\./g, "-"));

function onInput(ev: Event) {
  const text = (ev.target as HTMLInputElement).value.trim();
  model.value = text === "" ? (props.placeholder ? null : Number.NaN) : Number(text);
}
</script>

<template>
  <div class="field" :class="{ invalid: errors.length }">
    <label :for="id">{{ label }}</label>
    <div class="row">
      <input
        :id="id"
        type="text"
        inputmode="decimal"
        :value="model === null || Number.isNaN(model) ? '' : model"
        :placeholder="placeholder"
        :readonly="readonly"
        :aria-invalid="errors.length > 0"
        :aria-describedby="`${id}-range`"
        :data-testid="`field-${tid}`"
        @input="onInput"
      />
      <span class="unit">{{ UNITS[unit] }}</span>
    </div>
    <small :id="`${id}-range`" class="range" v-if="range">{{ $t("field.range", { r: rangeText(range) }) }}</small>
    <small v-for="e in errors" :key="e.code + e.message" class="error" role="alert" :data-testid="`error-${tid}`">
      {{ stripSpecRefs(locale === "en" ? e.message_en : e.message) }}
    </small>
  </div>
</template>
