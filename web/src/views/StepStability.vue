<script setup lang="ts">
import KatexFormula from "../components/common/KatexFormula.vue";
import QuestionList from "../components/common/QuestionList.vue";
import { incircleLatex, sbarLatex, stabilityPointsLatex, ZMP_LATEX } from "../model/formulas";
import { state } from "../stores/experiment";
</script>

<template>
  <section class="step" v-if="state.result">
    <KatexFormula :tex="ZMP_LATEX" />
    <KatexFormula v-for="s in state.result.summary.stages" :key="s.index" :tex="incircleLatex(s)" />
    <h3>{{ $t("stab.sbar") }} <small class="muted">({{ $t("stab.formula") }})</small></h3>
    <div data-testid="sbar-formula"><KatexFormula :tex="sbarLatex(state.result.summary.stages)" /></div>
    <div data-testid="stability-points-formula">
      <KatexFormula :tex="stabilityPointsLatex(state.result.summary.s_bar, state.result.summary.score.s_ref, state.result.summary.score.stability_points)" />
    </div>
    <QuestionList step="stability" />
  </section>
</template>
