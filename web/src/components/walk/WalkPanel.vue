<script setup lang="ts">
/**
 * The walk panel (issue #3 steps 8–9): the robot in 3D with play/pause, speed, a time scrubber
 * and the phase label, the synchronised plots under it and the plan per stage. In `pose` mode it
 * shows one pose (t = 0 unless `highlightTime`) with every label, without playback.
 *
 * Per-frame work stays out of Vue's reactivity: the scene lives in a `shallowRef`, the animation
 * loop mutates its meshes, and only the displayed time/index/phase are refs. Everything (WebGL
 * context, label elements, charts, observers, the loop) is released on unmount.
 */
import { computed, nextTick, onBeforeUnmount, onMounted, ref, shallowRef, useId, watch } from "vue";
import { useI18n } from "vue-i18n";

import type { Annotations } from "../../scene/rig";
import { RobotScene } from "../../scene/RobotScene";
import type { InputBody } from "../../model/document";
import type { ResultDoc } from "../../model/result";
import { formatNumber } from "../../model/units";
import PhysicsCheck, { type ReplaySection } from "./PhysicsCheck.vue";
import PlanTable from "./PlanTable.vue";
import SceneDescription from "./SceneDescription.vue";
import { advance, type Clock, play, SPEEDS } from "./playback";
import WalkPlots from "./WalkPlots.vue";

const props = withDefaults(
  defineProps<{
    result: ResultDoc;
    design?: InputBody;
    mode?: "walk" | "pose";
    highlightTime?: number;
    physicsCheck?: boolean;
  }>(),
  { mode: "walk", design: undefined, highlightTime: undefined, physicsCheck: true },
);
const { t, te, locale } = useI18n();

const canvasEl = ref<HTMLCanvasElement | null>(null);
const labelEl = ref<HTMLElement | null>(null);
const viewEl = ref<HTMLElement | null>(null);
const plots = ref<InstanceType<typeof WalkPlots> | null>(null);
const scene = shallowRef<RobotScene | null>(null);
const webglError = ref(false);
const descriptionId = `walk-description-${useId()}`;

const playing = ref(false);
const speed = ref(1);
const index = ref(0);
const time = ref(0);
const annotations = ref<Annotations>({ points: false, frames: false, angles: false, instruments: true, trails: true });
const follow = ref(true);

const ts = computed(() => props.result.timeseries);
const count = computed(() => ts.value.t_s.length);
const tEnd = computed(() => ts.value.t_s[count.value - 1] ?? 0);
const phaseLabel = computed(() => ts.value.phase_label[index.value] ?? "INIT");
const phaseText = computed(() => (te(`walk.phases.${phaseLabel.value}`) ? t(`walk.phases.${phaseLabel.value}`) : ""));
const currentStage = computed(() => ts.value.stage[index.value] ?? 0);
const isPose = computed(() => props.mode === "pose");

/** The event of the run worth jumping to: the first exit or the unreachable sample. */
const event = computed(() => {
  const s = props.result.summary;
  const n = (v: number, d = 2) => formatNumber(v, { decimals: d });
  if (s.first_exit) {
    const fe = s.first_exit;
    const reason =
      fe.reason === "zmp_outside"
        ? t("walk.status.zmp_outside", { depth: n(Math.abs(fe.margin_mm ?? 0)) })
        : t("walk.status.lift_off");
    return { time: fe.t_s, text: t("walk.status.fell", { t: n(fe.t_s), phase: fe.phase_label, reason }), kind: "fell" };
  }
  if (s.unreachable) {
    const u = s.unreachable;
    const reason = t(`walk.status.${u.reason}`, { d: n(u.hip_foot_distance_mm, 1) });
    // the view ends at the last reachable sample: the time said is the one shown (issue 9)
    return {
      time: tEnd.value,
      text: t("walk.status.unreachable", { t: n(tEnd.value), phase: u.phase_label, leg: u.leg, reason }),
      kind: "unreachable",
    };
  }
  if (props.result.status === "completed" && s.s_bar !== null) {
    return { time: null, text: t("walk.status.completed", { sbar: formatNumber(s.s_bar) }), kind: "completed" };
  }
  return null;
});

// ---- the animation loop (not reactive) --------------------------------------------------------
let clock: Clock = { time: 0, playing: false };
let raf = 0;
let lastFrame = 0;
let lastPlotUpdate = 0;
let dirty = true;
let observer: ResizeObserver | null = null;

function showIndex(i: number, forcePlots = false) {
  const sc = scene.value;
  if (sc) {
    sc.setPose(i);
    sc.ghost?.setTime(ts.value.t_s[i] ?? 0);
    dirty = true;
  }
  if (i !== index.value) index.value = i;
  const now = performance.now();
  if (forcePlots || !clock.playing) {
    plots.value?.setCursor(i, "exact");
    lastPlotUpdate = now;
  } else if (now - lastPlotUpdate > 50) {
    plots.value?.setCursor(i, "live");
    lastPlotUpdate = now;
  }
}

function indexAt(tt: number): number {
  const tsArr = ts.value.t_s;
  if (scene.value) return scene.value.rig.indexAtTime(tt);
  let i = 0;
  while (i + 1 < tsArr.length && tsArr[i + 1] <= tt) i++;
  return i;
}

function frame(now: number) {
  raf = requestAnimationFrame(frame);
  const elapsed = lastFrame ? now - lastFrame : 0;
  lastFrame = now;
  if (clock.playing) {
    clock = advance(clock, elapsed, speed.value, tEnd.value);
    time.value = clock.time;
    if (!clock.playing) {
      playing.value = false;
      scene.value?.restoreResolution();
    }
    showIndex(indexAt(clock.time), !clock.playing);
  }
  const sc = scene.value;
  if (sc) {
    if (clock.playing) sc.adapt(elapsed);
    if (sc.controls.update()) dirty = true;
    if (dirty || clock.playing) {
      sc.render();
      dirty = false;
    }
  }
}

function seek(tt: number) {
  const clamped = Math.min(Math.max(tt, 0), tEnd.value);
  clock = { ...clock, time: clamped };
  time.value = clamped;
  showIndex(indexAt(clamped), true);
}

/** The physics check's replayed robot, drawn as a ghost over the plan (null removes it). */
function onReplay(r: ReplaySection | null) {
  scene.value?.setGhost(r ? r.timeseries : null, ts.value.t_s[index.value] ?? 0);
  dirty = true;
}

function togglePlay() {
  if (clock.playing) {
    clock = { ...clock, playing: false };
    plots.value?.setCursor(index.value, "exact");
    scene.value?.restoreResolution();
    dirty = true;
  } else {
    clock = play(clock, tEnd.value);
    lastFrame = 0;
  }
  playing.value = clock.playing;
  time.value = clock.time;
}

function onScrub(e: Event) {
  const i = Number((e.target as HTMLInputElement).value);
  seek(ts.value.t_s[i] ?? 0);
}

function setAnnotation(key: keyof Annotations, value: boolean) {
  annotations.value = { ...annotations.value, [key]: value };
  scene.value?.setAnnotations({ [key]: value });
  dirty = true;
}

function resetView() {
  scene.value?.resetCamera();
  dirty = true;
}

function instrumentNames(): Record<string, string> {
  const keys = ["camera", "mass_spectrometer", "robotic_arm", "solar_panel", "radio_antenna"];
  return Object.fromEntries(keys.map((k) => [k, t(`walk.instruments.${k}`)]));
}

function buildScene() {
  scene.value?.dispose();
  scene.value = null;
  webglError.value = false;
  if (!canvasEl.value || !labelEl.value) return;
  if (isPose.value) annotations.value = { points: true, frames: true, angles: true, instruments: true, trails: false };
  try {
    scene.value = new RobotScene(props.result, {
      canvas: canvasEl.value,
      labelHost: labelEl.value,
      design: props.design,
      instrumentNames: instrumentNames(),
      annotations: annotations.value,
      follow: follow.value,
      cameraDistance: isPose.value ? 1.0 : 1.25,
    });
  } catch (err) {
    console.warn("walk panel: no 3D view", err);
    webglError.value = true;
    return;
  }
  // a wheel zoom (or any control change) is drawn at once, not at the next drag (issue 9)
  scene.value.controls.addEventListener?.("change", () => {
    dirty = true;
  });
  const view = viewEl.value;
  if (view) scene.value.resize(view.clientWidth, view.clientHeight);
  const start = Math.min(Math.max(props.highlightTime ?? 0, 0), tEnd.value);
  clock = { time: start, playing: false };
  playing.value = false;
  time.value = start;
  showIndex(indexAt(start), true);
  scene.value.resetCamera();
  dirty = true;
}

onMounted(() => {
  buildScene();
  if (!scene.value) showIndex(indexAt(props.highlightTime ?? 0), true);
  if (typeof ResizeObserver !== "undefined" && viewEl.value) {
    observer = new ResizeObserver(() => {
      const v = viewEl.value;
      if (v && scene.value) {
        scene.value.resize(v.clientWidth, v.clientHeight);
        dirty = true;
      }
    });
    observer.observe(viewEl.value);
  }
  raf = requestAnimationFrame(frame);
});

// a new result gets a new canvas: the old scene's dispose() loses its WebGL context for good
// (forceContextLoss), and a renderer made on that canvas again would get a null context (issue 9)
const canvasKey = ref(0);
watch(
  () => props.result,
  async () => {
    canvasKey.value += 1;
    await nextTick();
    buildScene();
  },
);
watch(
  () => props.highlightTime,
  (h) => {
    if (h === undefined || h === null) return;
    clock = { time: Math.min(Math.max(h, 0), tEnd.value), playing: false };
    playing.value = false;
    seek(h);
  },
);
watch(locale, () => {
  scene.value?.setInstrumentNames(instrumentNames());
  dirty = true;
});
watch(follow, (f) => {
  if (scene.value) scene.value.follow = f;
});

onBeforeUnmount(() => {
  cancelAnimationFrame(raf);
  observer?.disconnect();
  scene.value?.dispose();
  scene.value = null;
});

defineExpose({ seek, togglePlay, index, time, scene, plots });
</script>

<template>
  <section class="walk-panel" :data-mode="mode" :data-status="result.status">
    <!-- a pose (step 8) comes before the walk: the run's outcome is not shown there -->
    <div v-if="event && !isPose" class="walk-status" :class="event.kind" data-testid="walk-status">
      <span>{{ event.text }}</span>
      <button v-if="event.time !== null && !isPose" type="button" data-testid="walk-jump" @click="seek(event.time!)">
        {{ t("walk.status.jump") }}
      </button>
    </div>

    <div ref="viewEl" class="walk-view">
      <canvas
        :key="canvasKey"
        ref="canvasEl"
        class="walk-canvas"
        data-testid="walk-canvas"
        role="img"
        :aria-label="t('walk.title')"
        :aria-describedby="descriptionId"
      />
      <SceneDescription :id="descriptionId" :series="ts" :index="index" :playing="playing" />
      <div ref="labelEl" class="walk-labels" />
      <div v-if="webglError" class="walk-webgl-error" role="alert">{{ t("walk.webgl") }}</div>
      <div class="walk-phase" data-testid="walk-phase" :data-phase="phaseLabel">
        <strong>{{ phaseLabel }}</strong>
        <span v-if="currentStage > 0"> · {{ t("walk.stageOf", { k: currentStage }) }}</span>
        <span> · {{ phaseText }}</span>
        <span class="walk-phase-time"> · t = {{ formatNumber(Math.min(time, tEnd), { decimals: 2 }) }} s</span>
      </div>
    </div>

    <div v-if="!isPose" class="walk-controls">
      <button type="button" class="walk-play" data-testid="walk-play" :aria-pressed="playing" @click="togglePlay">
        {{ playing ? t("walk.pause") : time >= tEnd ? t("walk.restart") : t("walk.play") }}
      </button>
      <label class="walk-speed-label">
        {{ t("walk.speed") }}
        <select v-model.number="speed" data-testid="walk-speed">
          <option v-for="s in SPEEDS" :key="s" :value="s">{{ s }}×</option>
        </select>
      </label>
      <input
        class="walk-scrubber"
        type="range"
        data-testid="walk-scrubber"
        min="0"
        :max="count - 1"
        step="1"
        :value="index"
        :aria-label="t('walk.scrubber')"
        @input="onScrub"
      />
      <span class="walk-time"
        >{{ formatNumber(Math.min(time, tEnd), { decimals: 2 }) }} / {{ formatNumber(tEnd, { decimals: 2 }) }} s</span
      >
    </div>

    <div class="walk-toggles">
      <label v-for="key in ['points', 'frames', 'angles', 'instruments', 'trails'] as const" :key="key">
        <input
          type="checkbox"
          :checked="annotations[key]"
          :data-testid="`walk-show-${key}`"
          @change="setAnnotation(key, ($event.target as HTMLInputElement).checked)"
        />
        {{ t(`walk.show.${key}`) }}
      </label>
      <label>
        <input v-model="follow" type="checkbox" data-testid="walk-follow" />
        {{ t("walk.show.follow") }}
      </label>
      <button type="button" class="walk-reset" @click="resetView">{{ t("walk.resetView") }}</button>
      <span class="walk-legend">{{ t("walk.legend") }}</span>
    </div>

    <template v-if="!isPose">
      <WalkPlots ref="plots" :result="result" :initial-index="index" @seek="seek" />
      <PlanTable :stages="result.summary.stages" :current-stage="currentStage" />
      <PhysicsCheck
        v-if="physicsCheck && result.status !== 'unreachable'"
        :design="design ?? result.input"
        :time="time"
        @replay="onReplay"
        @seek="seek"
      />
    </template>
  </section>
</template>

<style scoped>
.walk-panel {
  display: flex;
  flex-direction: column;
  gap: 6px;
}
.walk-status {
  padding: 6px 10px;
  border-radius: 6px;
  font-size: 14px;
  display: flex;
  gap: 10px;
  align-items: center;
}
.walk-status.completed {
  background: #e6f4ea;
  color: #1e5631;
}
.walk-status.fell,
.walk-status.unreachable {
  background: #fdecea;
  color: #8a1c1c;
}
.walk-view {
  position: relative;
  width: 100%;
  height: 460px;
  border-radius: 8px;
  overflow: hidden;
  background: #eef2f6;
}
.walk-canvas {
  display: block;
  width: 100%;
  height: 100%;
}
.walk-labels {
  position: absolute;
  inset: 0;
  pointer-events: none;
}
.walk-webgl-error {
  position: absolute;
  inset: 40% 10% auto;
  text-align: center;
  color: #8a1c1c;
}
.walk-phase {
  position: absolute;
  left: 10px;
  top: 8px;
  background: rgba(255, 255, 255, 0.85);
  padding: 3px 8px;
  border-radius: 4px;
  font-size: 14px;
}
.walk-controls {
  display: flex;
  align-items: center;
  gap: 10px;
}
.walk-play {
  min-width: 84px;
}
.walk-scrubber {
  flex: 1;
}
.walk-time {
  font-variant-numeric: tabular-nums;
  min-width: 130px;
  text-align: right;
}
.walk-toggles {
  display: flex;
  flex-wrap: wrap;
  gap: 4px 14px;
  font-size: 13px;
  align-items: center;
}
.walk-legend {
  color: #556;
}
</style>

<style>
/* Labels of the 3D view (CSS2D elements are outside the scoped tree). */
.scene-label {
  font:
    600 12px/1.1 system-ui,
    sans-serif;
  color: #111;
  text-shadow:
    0 0 3px #fff,
    0 0 3px #fff,
    0 0 2px #fff;
  white-space: nowrap;
}
.scene-label sub {
  font-size: 0.72em;
}
.scene-label.label-angle {
  color: #6a1b9a;
  font-style: italic;
}
.scene-label.label-axis {
  font-size: 11px;
}
.scene-label.label-axis-x {
  color: #b71c1c;
}
.scene-label.label-axis-y {
  color: #1b5e20;
}
.scene-label.label-axis-z {
  color: #0d47a1;
}
.scene-label.label-instrument {
  font-weight: 500;
  font-size: 11px;
  background: rgba(255, 255, 255, 0.78);
  padding: 1px 4px;
  border-radius: 3px;
  text-shadow: none;
}
</style>
