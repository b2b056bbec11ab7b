<script setup lang="ts">
// Coordinate transforms (SPEC §3.2, §4.10, §4.12): ᴮT_F and ᶠT_Hᵢ at the cursor with the
// student's O, φ and hip offsets, the foot Pᵢ carried from ΣHᵢ to ΣB, and the frames in 3D.
import { computed, ref } from "vue";
import { useI18n } from "vue-i18n";
import type { ResultDoc, Vec3 } from "../../model/result";
import { cursorIndex } from "./cursor";
import FramesView from "./FramesView.vue";
import KpFormula from "./KpFormula.vue";
import { at, runInputs, sampleAt } from "./series";
import { bTf, bTfLatex, fTh, fThLatex, footInH, hipOffsetF, matMul, matVec, transformLatex, plain } from "./tex";

const props = defineProps<{ result: ResultDoc }>();
const { t } = useI18n();
const leg = ref(1);
const s = computed(() => sampleAt(props.result, cursorIndex(props.result)));
const inp = computed(() => runInputs(props.result));
const carried = computed(() => {
  const x = s.value;
  if (!x) return null;
  const k = leg.value - 1;
  // the engine's ᶠOQᵢ and ᴴPᵢ (summary.hip_offsets_F_mm, hip_foot_F_mm); a document without them
  // (an older run) gets them from the same SPEC §3.3 offsets and §4.10 vector, from its points
  const offsets = props.result.summary.hip_offsets_F_mm as Vec3[] | undefined;
  const oq = offsets?.[k] ?? hipOffsetF(leg.value, inp.value.length_mm, inp.value.width_mm);
  const TBF = bTf(x.O, x.pitchDeg);
  const TFH = fTh(oq);
  const pH =
    at<Vec3[]>(props.result, "hip_foot_F_mm", cursorIndex(props.result))?.[k] ??
    footInH(x.O, x.pitchDeg, x.foot[k], oq);
  const pB = matVec(matMul(TBF, TFH), [...pH, 1]);
  return { oq, TBF, TFH, pH, pB, engine: x.foot[leg.value - 1] as Vec3 };
});
</script>

<template>
  <div v-if="s && carried" class="kp-page">
    <p>{{ $t("kp.transforms.intro") }}</p>
    <label>
      {{ $t("kp.leg") }}
      <select v-model.number="leg" data-testid="kp-leg">
        <option v-for="i in 4" :key="i" :value="i">{{ t("kp.legN", { i }) }}</option>
      </select>
    </label>
    <KpFormula testid="kp-tf-bf" :tex="bTfLatex(s.O, s.pitchDeg)" />
    <KpFormula testid="kp-tf-fh" :tex="fThLatex(carried.oq, leg)" />
    <KpFormula testid="kp-tf-carry" :tex="transformLatex(carried.TBF, carried.TFH, carried.pH, carried.pB, leg)" />
    <p class="kp-result">
      {{ $t("kp.transforms.engineFoot") }}:
      <b data-testid="kp-tf-engine">P{{ leg }} = ({{ carried.engine.map((v) => plain(v)).join(", ") }}) mm</b> ·
      {{ $t("kp.check") }}:
      <span data-testid="kp-tf-check"
        >({{
          carried.pB
            .slice(0, 3)
            .map((v) => plain(v))
            .join(", ")
        }}) mm</span
      >
    </p>
    <p class="muted">{{ $t("kp.transforms.carried") }}</p>
    <FramesView
      :origin="s.O"
      :pitch-deg="s.pitchDeg"
      :slope-deg="inp.slope_deg"
      :hip="s.hip"
      :knee="s.knee"
      :foot="s.foot"
      :leg="leg"
      :length="inp.length_mm"
      :width="inp.width_mm"
      :label="$t('kp.transforms.view')"
    />
  </div>
</template>
