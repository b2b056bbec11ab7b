<script setup lang="ts">
/**
 * The physics check (物理校核, issue 11): after the walk, the planned gait replayed in MuJoCo by
 * the service (`POST /api/replays`), with a what-if slider for μ. It reports walks / slides / tips
 * in the student's language, plots the stance-foot slip and the body tilt on the walk's time
 * cursor, and hands the replayed robot to the 3D view as a ghost (`replay` event). It never
 * changes the grade. Messages are local to this panel (zh-CN default, English).
 */
import { computed, nextTick, onBeforeUnmount, ref, shallowRef, watch } from "vue";
import { useI18n } from "vue-i18n";

import { replayDesign } from "../../api";
import { echarts, type ECharts } from "../../charts/echarts";
import { formatNumber } from "../../model/units";
import { defaultDocument, type InputBody } from "../../model/document";
import type { ReplaySection } from "../../model/result";

export type { ReplaySection };

const props = defineProps<{ design: InputBody; time: number }>();
const emit = defineEmits<{ (e: "replay", r: ReplaySection | null): void; (e: "seek", t: number): void }>();
const { locale } = useI18n();

const TEXT = {
  zh: {
    title: "物理校核（MuJoCo 多体回放）",
    intro: "把规划的关节角交给刚体机器人在所选重力与摩擦下真实地走一遍：它真的能走吗？此结果不计入成绩。",
    run: "运行物理校核",
    rerun: "重新运行",
    running: "正在回放…",
    mu: "摩擦系数 μ（假设分析）",
    walks: "能走",
    slides: "打滑",
    tips: "倾翻",
    at: "t = {t} s 起",
    slip: "支撑足滑移 [mm]",
    tilt: "机身倾斜 [°]",
    ghost: "橙色线框 = 回放中的机器人（叠加在规划上）",
    error: "物理校核失败：",
  },
  en: {
    title: "Physics check (MuJoCo multibody replay)",
    intro:
      "The planned joint angles drive a rigid robot under the chosen gravity and friction: does it really walk? This never changes the grade.",
    run: "Run the physics check",
    rerun: "Run again",
    running: "Replaying…",
    mu: "friction coefficient μ (what-if)",
    walks: "walks",
    slides: "slides",
    tips: "tips",
    at: "from t = {t} s",
    slip: "stance-foot slip [mm]",
    tilt: "body tilt [°]",
    ghost: "orange wireframe = the replayed robot (over the plan)",
    error: "the physics check failed: ",
  },
};
const en = computed(() => locale.value.startsWith("en"));
const L = computed(() => (en.value ? TEXT.en : TEXT.zh));

const mu = ref<number>(Number(props.design.gait?.mu ?? 0.1));
const running = ref(false);
const progress = ref(0);
const error = ref("");
const replay = shallowRef<ReplaySection | null>(null);
const chartEl = ref<HTMLElement | null>(null);
let chart: ECharts | null = null;
let timer = 0;

const verdict = computed(() => replay.value?.summary.verdict ?? null);
const explanation = computed(() => (replay.value ? replay.value.summary.explanation[en.value ? "en" : "zh"] : ""));
const when = computed(() => {
  const t = replay.value?.summary.verdict_t_s;
  return t === null || t === undefined ? "" : L.value.at.replace("{t}", formatNumber(t, { decimals: 2 }));
});

/** Expected duration of a replay [s]: about 20 ms of computing per second of gait, here. */
function expectedSeconds(): number {
  const g = props.design.gait ?? defaultDocument().gait;
  const T = 4 * (g.T_su_s + g.T_sw_s);
  return 0.5 + 0.025 * T;
}

async function run() {
  running.value = true;
  error.value = "";
  progress.value = 0;
  const start = performance.now();
  const est = expectedSeconds() * 1000;
  timer = window.setInterval(() => {
    progress.value = Math.min(0.95, (performance.now() - start) / est);
  }, 100);
  try {
    const asked = mu.value;
    // the run's echoed input (SPEC §6.1 `input`) is a complete input document
    const out = await replayDesign(props.design, { mu: asked, out_dt_s: 0.1 });
    if (asked !== mu.value) pending = true;
    if ("errors" in out) {
      error.value = out.errors.map((e) => (en.value ? e.message_en : e.message)).join("; ");
      replay.value = null;
    } else {
      replay.value = out.replay;
    }
    progress.value = 1;
  } catch (err) {
    error.value = String((err as Error).message ?? err);
    replay.value = null;
  } finally {
    window.clearInterval(timer);
    running.value = false;
  }
  emit("replay", replay.value);
  await nextTick(); // the chart's box is laid out only once the verdict is shown
  draw();
  if (pending) {
    pending = false;
    void run();
  }
}

let pending = false;

/** A new μ re-runs the replay (once more after the current one if it is still running). */
function onMu() {
  if (!replay.value && !error.value) return;
  if (running.value) pending = true;
  else void run();
}

function maxSlip(row: (number | null)[]): number {
  let m = 0;
  for (const v of row) if (v !== null && v > m) m = v;
  return m;
}

function draw() {
  const r = replay.value;
  if (!r || !chartEl.value) return;
  chart ??= echarts.init(chartEl.value, undefined, { renderer: "canvas" });
  const ts = r.timeseries;
  chart.setOption(
    {
      animation: false,
      grid: { left: 72, right: 56, top: 28, bottom: 28 },
      legend: { top: 0, data: [L.value.slip, L.value.tilt] },
      tooltip: { trigger: "axis" },
      xAxis: { type: "value", name: "t [s]", min: 0, max: ts.t_s[ts.t_s.length - 1] },
      yAxis: [
        {
          type: "value",
          name: "mm",
          scale: true,
          axisLabel: { formatter: (v: number) => formatNumber(v, { sig: 3 }) },
        },
        { type: "value", name: "°", scale: true },
      ],
      series: [
        {
          name: L.value.slip,
          type: "line",
          showSymbol: false,
          data: ts.t_s.map((t, i) => [t, maxSlip(ts.slip_mm[i])]),
          markLine: {
            symbol: "none",
            silent: true,
            animation: false,
            lineStyle: { color: "#333" },
            data: [{ xAxis: props.time }],
          },
        },
        {
          name: L.value.tilt,
          type: "line",
          yAxisIndex: 1,
          showSymbol: false,
          data: ts.t_s.map((t, i) => [t, ts.tilt_deg[i]]),
        },
      ],
    },
    true,
  );
  chart.resize();
  chart.getZr().off("click");
  chart.getZr().on("click", (e: { offsetX: number; offsetY: number }) => {
    const p = chart?.convertFromPixel({ gridIndex: 0 }, [e.offsetX, e.offsetY]) as number[] | undefined;
    if (p && Number.isFinite(p[0])) emit("seek", p[0]);
  });
}

let lastCursor = 0;
watch(
  () => props.time,
  (t) => {
    const now = performance.now();
    if (!chart || now - lastCursor < 100) return;
    lastCursor = now;
    chart.setOption({ series: [{ markLine: { data: [{ xAxis: t }] } }] }, { lazyUpdate: true, silent: true });
  },
);
watch(locale, () => draw());

onBeforeUnmount(() => {
  window.clearInterval(timer);
  chart?.dispose();
  chart = null;
});
</script>

<template>
  <section class="physics-check" data-testid="physics-check" :data-verdict="verdict ?? ''">
    <h3>{{ L.title }}</h3>
    <p class="physics-intro">{{ L.intro }}</p>
    <div class="physics-controls">
      <button type="button" data-testid="physics-run" :disabled="running" @click="run">
        {{ replay ? L.rerun : L.run }}
      </button>
      <label class="physics-mu">
        {{ L.mu }} = <b data-testid="physics-mu-value">{{ formatNumber(mu, { decimals: 2 }) }}</b>
        <input
          v-model.number="mu"
          type="range"
          min="0.05"
          max="1.2"
          step="0.05"
          data-testid="physics-mu"
          :aria-label="L.mu"
          @change="onMu"
        />
      </label>
    </div>
    <div
      v-if="running"
      class="physics-progress"
      data-testid="physics-progress"
      role="progressbar"
      :aria-valuenow="Math.round(progress * 100)"
      aria-valuemin="0"
      aria-valuemax="100"
    >
      <div class="physics-bar" :style="{ width: `${Math.round(progress * 100)}%` }" />
      <span>{{ L.running }}</span>
    </div>
    <div v-if="error" class="physics-error" role="alert">{{ L.error }}{{ error }}</div>
    <div
      v-if="replay"
      class="physics-verdict"
      :class="verdict ?? ''"
      data-testid="physics-verdict"
      :data-verdict="verdict"
    >
      <b>{{ L[verdict ?? "walks"] }}</b> <span v-if="when">（{{ when }}）</span>
      <p data-testid="physics-explanation">{{ explanation }}</p>
      <small>{{ L.ghost }}</small>
    </div>
    <div v-show="replay" ref="chartEl" class="physics-chart" data-testid="physics-chart" />
  </section>
</template>

<style scoped>
.physics-check {
  border: 1px solid #d0d7de;
  border-radius: 8px;
  padding: 8px 12px;
  margin-top: 8px;
}
.physics-check h3 {
  margin: 0 0 4px;
  font-size: 16px;
}
.physics-intro {
  margin: 0 0 6px;
  color: #555;
  font-size: 13px;
}
.physics-controls {
  display: flex;
  gap: 16px;
  align-items: center;
  flex-wrap: wrap;
}
.physics-mu input {
  vertical-align: middle;
  width: 220px;
}
.physics-progress {
  position: relative;
  height: 18px;
  background: #eee;
  border-radius: 9px;
  margin: 6px 0;
  font-size: 12px;
  text-align: center;
  overflow: hidden;
}
.physics-bar {
  position: absolute;
  inset: 0 auto 0 0;
  background: #f4a261;
}
.physics-progress span {
  position: relative;
}
.physics-verdict {
  margin: 6px 0;
  padding: 6px 10px;
  border-radius: 6px;
}
.physics-verdict.walks {
  background: #e6f4ea;
}
.physics-verdict.slides {
  background: #fff4e5;
}
.physics-verdict.tips {
  background: #fde8e8;
}
.physics-verdict p {
  margin: 4px 0;
}
.physics-chart {
  width: 100%;
  height: 220px;
}
.physics-error {
  color: #b00020;
}
</style>
