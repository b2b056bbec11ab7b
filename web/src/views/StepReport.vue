<script setup lang="ts">
import { computed } from "vue";
import { statusKey } from "../model/result";
import { useI18n } from "vue-i18n";
import KatexFormula from "../components/common/KatexFormula.vue";
import RichText from "../components/common/RichText.vue";
import { INSTRUMENTS, MATERIALS } from "../model/catalog";
import { sbarLatex } from "../model/formulas";
import { axisTicks, plotPoints } from "../model/reportPlot";
import { formatAny, formatNumber } from "../model/units";
import { quizPoints, state } from "../stores/experiment";

const { locale, t } = useI18n();
const r = computed(() => state.result);
const when = new Date().toISOString().slice(0, 16).replace("T", " ");
const marginPlot = computed(() => {
  if (!r.value) return null;
  const ts = r.value.timeseries;
  return plotPoints((ts.t_s ?? []) as number[], (ts.margin_mm ?? []) as (number | null)[], { x: 40, y: 10, w: 540, h: 160 });
});
const tTicks = computed(() => (marginPlot.value ? axisTicks(marginPlot.value.t0, marginPlot.value.t1, 40, 540, 8) : []));
const vTicks = computed(() => (marginPlot.value ? axisTicks(marginPlot.value.vmin, marginPlot.value.vmax, 0, 160, 5) : []));
const name = (k: string, tab: Record<string, { zh: string; en: string }>) => (locale.value === "en" ? tab[k]?.en : tab[k]?.zh) ?? k;

const printPage = () => window.print();

/**
 * The PDF is the report page itself, rendered to an image page by page (html2canvas), so it has
 * both languages, the formulas and the plot exactly as printed; jsPDF's own fonts have no CJK glyphs.
 */
async function downloadPdf() {
  const [{ jsPDF }, { default: html2canvas }] = await Promise.all([import("jspdf"), import("html2canvas")]);
  const el = document.querySelector<HTMLElement>('[data-testid="report"]');
  if (!el) return;
  const canvas = await html2canvas(el, {
    scale: 2,
    backgroundColor: "#ffffff",
    ignoreElements: (node) => node.classList?.contains("no-print") ?? false,
  });
  const pdf = new jsPDF({ unit: "mm", format: "a4" });
  const margin = 10;
  const width = 210 - 2 * margin;
  const pxPerMm = canvas.width / width;
  const pagePx = Math.floor((297 - 2 * margin) * pxPerMm);
  for (let top = 0, page = 0; top < canvas.height; top += pagePx, page++) {
    const slice = document.createElement("canvas");
    slice.width = canvas.width;
    slice.height = Math.min(pagePx, canvas.height - top);
    slice.getContext("2d")?.drawImage(canvas, 0, -top);
    if (page > 0) pdf.addPage();
    pdf.addImage(slice.toDataURL("image/jpeg", 0.92), "JPEG", margin, margin, width, slice.height / pxPerMm);
  }
  pdf.setProperties({ title: t("report.title"), author: `${state.student.name} ${state.student.number}` });
  pdf.save(`quadlab-report-${state.student.number || "design"}.pdf`);
}
</script>

<template>
  <!-- App.vue puts data-testid="view-report" on this root; the report itself keeps "report" -->
  <section class="step">
    <div class="report" data-testid="report">
    <div class="no-print row">
      <button type="button" data-testid="btn-print" @click="printPage">{{ $t("report.print") }}</button>
      <button type="button" class="primary" data-testid="btn-pdf" @click="downloadPdf">{{ $t("report.pdf") }}</button>
    </div>
    <h2>{{ $t("report.title") }}</h2>
    <p>{{ $t("app.student") }}: {{ state.student.name }} {{ state.student.number }} · {{ $t("report.generated") }}: {{ when }} UTC</p>
    <h3>{{ $t("report.design") }}</h3>
    <table>
      <tr><th>{{ $t("frame.material") }}</th><td>{{ name(state.doc.frame.material, MATERIALS) }}, l = {{ state.doc.frame.length_mm }} mm, w = {{ state.doc.frame.width_mm }} mm</td></tr>
      <tr><th>{{ $t("legs.material") }}</th><td>{{ name(state.doc.legs.material, MATERIALS) }}, {{ $t(`legs.${state.doc.legs.section.type}`) }}, L₁ = {{ state.doc.legs.L1_mm }} mm, L₂ = {{ state.doc.legs.L2_mm }} mm</td></tr>
      <tr><th>{{ $t("env.slope") }}</th><td>{{ state.doc.slope_deg }}°, {{ $t(`env.${state.doc.gravity.environment}`) }}</td></tr>
      <tr><th>{{ $t("gait.trajectory") }}</th><td>{{ $t(`gait.${state.doc.swing_trajectory}`) }}</td></tr>
      <tr><th>{{ $t("steps.instruments") }}</th><td>{{ Object.entries(state.doc.layout).map(([c, k]) => `${c}: ${name(k, INSTRUMENTS)}`).join(locale === "en" ? "; " : "；") }}</td></tr>
    </table>
    <template v-if="r">
      <h3>{{ $t("report.results") }}</h3>
      <p>{{ $t("result.status") }}: {{ $t(statusKey(r.status)) }} · M_tot = {{ formatNumber(r.summary.masses_kg.total) }} kg · s̄ = {{ formatNumber(r.summary.s_bar) }}</p>
      <KatexFormula v-if="r.status === 'completed'" :tex="sbarLatex(r.summary.stages)" />
      <svg v-if="marginPlot" viewBox="0 0 600 210" width="600" data-testid="report-margin-plot" role="img" aria-label="σ(t)">
        <rect x="40" y="10" width="540" height="160" fill="none" stroke="#94a3b8" />
        <g v-for="k in vTicks" :key="`v${k.value}`" data-testid="report-plot-vtick">
          <line x1="36" :y1="170 - k.pos" x2="580" :y2="170 - k.pos" :stroke="k.value === 0 ? '#64748b' : '#e2e8f0'" />
          <text x="33" :y="173 - k.pos" font-size="10" text-anchor="end">{{ formatNumber(k.value) }}</text>
        </g>
        <g v-for="k in tTicks" :key="`t${k.value}`" data-testid="report-plot-ttick">
          <line :x1="k.pos" y1="170" :x2="k.pos" y2="175" stroke="#64748b" />
          <text :x="k.pos" y="186" font-size="10" text-anchor="middle">{{ formatNumber(k.value) }}</text>
        </g>
        <polyline :points="marginPlot.pts.map((p) => p.join(',')).join(' ')" fill="none" stroke="#2563eb" stroke-width="1.5" />
        <text x="310" y="203" font-size="11" text-anchor="middle">{{ $t("report.timeAxis") }}</text>
        <text x="10" y="90" font-size="11" text-anchor="middle" transform="rotate(-90 10 90)">σ [mm]</text>
      </svg>
    </template>
    <h3>{{ $t("report.answers") }}</h3>
    <ol>
      <li v-for="q in state.questions" :key="q.id">
        <RichText :text="locale === 'en' ? q.prompt_en : q.prompt_zh" /> — {{ q.submitted ? `${formatAny(q.answer)} · ${q.points ?? 0}/5` : "—" }}
      </li>
    </ol>
    <p><b>{{ $t("result.grade") }}:</b> {{ state.finished?.grade ?? "—" }} ({{ $t("result.quiz") }} {{ state.finished?.quiz_points ?? (state.questions.some((q) => q.submitted && q.points == null) ? $t("release.notReleased") : quizPoints) }} / 60)</p>
    <span class="muted" hidden>{{ t("app.title") }}</span>
    </div>
  </section>
</template>
