<script setup lang="ts">
import { stripSpecRefs } from "../../model/studentText";
import { labelled } from "./fieldText";
// A numeric input validated as typed: the range is shown, the error sits next to the field. The
// field shows exactly what was typed; text that is not a plain number is refused next to it.
import { computed, ref, watch } from "vue";
import { parseNumberText } from "../../model/numberText";
import { useI18n } from "vue-i18n";
import { errorMap, state } from "../../stores/experiment";
import { fieldLabel, fieldUnit, rangeOf, rangeText } from "../../model/validate";
import { UNITS } from "../../model/units";

// the label, unit and range are the field table's (a label may be given where the screen says more)
const props = defineProps<{
  field: string;
  label?: string;
  step?: number;
  readonly?: boolean;
  placeholder?: string;
}>();
const model = defineModel<number | null>({ required: true });
const { locale } = useI18n();
const label = computed(() => props.label ?? fieldLabel(props.field, locale.value));
const unit = computed(() => fieldUnit(props.field));
const range = computed(() => rangeOf(props.field, state.doc));
const errors = computed(() => errorMap.value[props.field] ?? []);
const id = computed(() => `f-${props.field.replace(/\./g, "-")}`);
const tid = computed(() => props.field.replace(/\./g, "-"));

const shown = (v: number | null) => (v === null || Number.isNaN(v) ? "" : String(v));
const text = ref(shown(model.value));
const notANumber = computed(() => Number.isNaN(parseNumberText(text.value) as number));

function onInput(ev: Event) {
  text.value = (ev.target as HTMLInputElement).value;
  const v = parseNumberText(text.value);
  model.value = v === null ? (props.placeholder ? null : Number.NaN) : v;
}
// a value set from outside (a loaded attempt, a reset) replaces the text; the student's own typing stays
watch(model, (v) => {
  const typed = parseNumberText(text.value);
  const same =
    typed === v ||
    (typed !== null && Number.isNaN(typed) && Number.isNaN(v as number)) ||
    (typed === null && (v === null || Number.isNaN(v as number)));
  if (!same) text.value = shown(v);
});
</script>

<template>
  <div class="field" :class="{ invalid: notANumber || errors.length }">
    <label :for="id">{{ label }}</label>
    <div class="row">
      <input
        :id="id"
        type="text"
        inputmode="decimal"
        :value="text"
        :placeholder="placeholder"
        :readonly="readonly"
        :aria-invalid="notANumber || errors.length > 0"
        :aria-describedby="`${id}-range`"
        :data-testid="`field-${tid}`"
        @input="onInput"
      />
      <span class="unit">{{ UNITS[unit] }}</span>
    </div>
    <small :id="`${id}-range`" class="range" v-if="range">{{ $t("field.range", { r: rangeText(range) }) }}</small>
    <small v-if="notANumber" class="error" role="alert" :data-testid="`error-${tid}`">
      {{ $t("field.notNumber", { label, r: range ? rangeText(range) : "" }) }}
    </small>
    <small
      v-for="e in notANumber ? [] : errors"
      :key="e.code + e.message"
      class="error"
      role="alert"
      :data-testid="`error-${tid}`"
    >
      {{ labelled(stripSpecRefs(locale === "en" ? e.message_en : e.message), field, label) }}
    </small>
  </div>
</template>
