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

async function downloadPdf() {
  const { jsPDF } = await import("jspdf");
  const pdf = new jsPDF({ unit: "mm", format: "a4" });
  const d = state.doc;
  let y = 15;
  const line = (s: string, size = 10) => {
    pdf.setFontSize(size);
    pdf.text(s, 15, y);
    y += size * 0.5 + 1.5;
  };
  // Latin text only: jsPDF's built-in fonts have no CJK glyphs (the printed page has both languages).
  line("quadlab - low-gravity quadruped virtual lab: experiment report", 14);
  line(`Student: ${state.student.name} (${state.student.number})   Generated: ${when} UTC`);
  line("Design", 12);
  line(`Frame: ${d.frame.material}, l = ${d.frame.length_mm} mm, w = ${d.frame.width_mm} mm`);
  line(`Legs: ${d.legs.material}, ${JSON.stringify(d.legs.section)}, L1 = ${d.legs.L1_mm} mm, L2 = ${d.legs.L2_mm} mm`);
  line(`Slope ${d.slope_deg} deg, gravity ${d.gravity.environment}${d.gravity.environment === "custom" ? ` (${d.gravity.g_mps2} m/s2)` : ""}, trajectory ${d.swing_trajectory}`);
  line(`Layout: ${Object.entries(d.layout).map(([c, k]) => `${c}:${k}`).join(", ")}`);
  if (r.value) {
    const s = r.value.summary;
    line("Results", 12);
    line(`Status: ${r.value.status}   s_bar = ${formatNumber(s.s_bar)}   stability points = ${s.score.stability_points_rounded}`);
    line(`Masses [kg]: plate ${formatNumber(s.masses_kg.frame_plate)}, instruments ${formatNumber(s.masses_kg.instruments)}, thigh ${formatNumber(s.masses_kg.thigh)}, shank ${formatNumber(s.masses_kg.shank)}, total ${formatNumber(s.masses_kg.total)}`);
    line(`Frame CoM F [mm]: (${s.frame_com_F_mm.map((v) => formatNumber(v, { decimals: 2 })).join(", ")})`);
    for (const st of s.stages)
      line(`Stage ${st.index} ${st.name}: S_x = ${formatNumber(st.step_length_mm, { decimals: 1 })} mm, r = ${formatNumber(st.incircle_radius_mm, { decimals: 1 })} mm, mean margins ${formatNumber(st.mean_margin_support_mm, { decimals: 1 })} / ${formatNumber(st.mean_margin_swing_mm, { decimals: 1 })} mm`);
    if (s.first_exit) line(`Fell: phase ${s.first_exit.phase_label}, t = ${formatNumber(s.first_exit.t_s, { decimals: 2 })} s, margin ${formatNumber(s.first_exit.margin_mm)} mm`);
    if (s.unreachable) line(`Unreachable: leg ${s.unreachable.leg}, phase ${s.unreachable.phase_label}, t = ${formatNumber(s.unreachable.t_s, { decimals: 2 })} s, ${s.unreachable.reason}`);
    const mp = plotPoints((r.value.timeseries.t_s ?? []) as number[], (r.value.timeseries.margin_mm ?? []) as (number | null)[], { x: 15, y: y + 2, w: 180, h: 45 });
    line("Stability margin sigma(t) [mm]", 11);
    pdf.setDrawColor(37, 99, 235);
    for (let i = 1; i < mp.pts.length; i++) pdf.line(mp.pts[i - 1][0], mp.pts[i - 1][1], mp.pts[i][0], mp.pts[i][1]);
    pdf.setDrawColor(0);
    pdf.rect(15, y, 180, 47);
    pdf.setFontSize(7);
    for (const k of axisTicks(mp.t0, mp.t1, 15, 180, 8)) {
      pdf.line(k.pos, y + 47, k.pos, y + 48.5);
      pdf.text(formatNumber(k.value), k.pos, y + 51, { align: "center" });
    }
    pdf.text("t [s]", 195, y + 51, { align: "right" });
    y += 56;
  }
  line("Answers", 12);
  state.questions.forEach((q, i) => {
    if (y > 280) {
      pdf.addPage();
      y = 15;
    }
    line(`${i + 1}. [${q.id}] ${q.submitted ? `${q.points ?? 0}/5, answer ${formatAny(q.answer)}` : "not answered"}`, 9);
  });
  line(`Quiz points: ${state.finished?.quiz_points ?? quizPoints.value} / 60   Grade: ${state.finished?.grade ?? "-"}`, 12);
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
    <p><b>{{ $t("result.grade") }}:</b> {{ state.finished?.grade ?? "—" }} ({{ $t("result.quiz") }} {{ state.finished?.quiz_points ?? quizPoints }} / 60)</p>
    <span class="muted" hidden>{{ t("app.title") }}</span>
    </div>
  </section>
</template>
