<script setup lang="ts">
/**
 * The synchronised plots of the walk: one ECharts instance per plot, all sharing one time cursor
 * (moved imperatively by the parent through `setCursor`, outside Vue's reactivity) and one
 * axis-pointer group. Clicking a time plot asks the parent to seek there (`seek` event).
 */
import { computed, onBeforeUnmount, onMounted, ref, watch } from 'vue'
import { useI18n } from 'vue-i18n'

import { echarts, type ECharts } from '../../charts/echarts'
import { type ChartNames, DEFAULT_NAMES, PLOTS, type PlotKey, plotAvailable, plotCursorPatch, plotOption } from '../../charts/options'
import type { ResultDocument } from '../../scene/types'

const props = defineProps<{ result: ResultDocument; initialIndex?: number }>()
const emit = defineEmits<{ seek: [time: number] }>()
const { t, locale } = useI18n()

const keys = computed<PlotKey[]>(() => PLOTS.filter((k) => plotAvailable(k, props.result)))
const els = new Map<PlotKey, HTMLElement>()
const charts = new Map<PlotKey, ECharts>()
const group = `walk-${Math.random().toString(36).slice(2)}`
let index = props.initialIndex ?? 0
let observer: ResizeObserver | null = null
const host = ref<HTMLElement | null>(null)

function names(): ChartNames {
  const n = { ...DEFAULT_NAMES }
  for (const k of Object.keys(n) as (keyof ChartNames)[]) n[k] = t(`walk.chart.${k}`)
  return n
}

function setEl(key: PlotKey, el: unknown) {
  if (el instanceof HTMLElement) els.set(key, el)
  else els.delete(key)
}

function build() {
  dispose()
  const n = names()
  for (const key of keys.value) {
    const el = els.get(key)
    if (!el) continue
    const chart = echarts.init(el, undefined, { renderer: 'canvas' })
    chart.setOption(plotOption(key, props.result, index, n))
    chart.group = group
    if (key !== 'zmp') {
      chart.getZr().on('click', (e: { offsetX: number; offsetY: number }) => {
        const p = chart.convertFromPixel({ gridIndex: 0 }, [e.offsetX, e.offsetY]) as number[] | undefined
        if (p && Number.isFinite(p[0])) emit('seek', p[0])
      })
    }
    charts.set(key, chart)
  }
  echarts.connect(group)
}

function dispose() {
  for (const c of charts.values()) c.dispose()
  charts.clear()
  echarts.disconnect(group)
}

/** Move every plot's cursor to series index i (called by the panel, throttled). */
function setCursor(i: number) {
  index = i
  for (const [key, chart] of charts) chart.setOption(plotCursorPatch(key, props.result, i), { lazyUpdate: true, silent: true })
}

function resize() {
  for (const c of charts.values()) c.resize()
}

onMounted(() => {
  build()
  if (typeof ResizeObserver !== 'undefined' && host.value) {
    observer = new ResizeObserver(() => resize())
    observer.observe(host.value)
  }
})
watch(() => props.result, () => {
  index = 0
  // Wait for the plot containers of the new document to be rendered.
  queueMicrotask(build)
})
watch(locale, () => {
  const n = names()
  for (const [key, chart] of charts) chart.setOption(plotOption(key, props.result, index, n), { notMerge: true })
})
onBeforeUnmount(() => {
  observer?.disconnect()
  dispose()
})

defineExpose({ setCursor, resize })
</script>

<template>
  <div ref="host" class="walk-plots" data-testid="walk-plots">
    <figure v-for="key in keys" :key="key" class="walk-plot" :data-testid="`walk-plot-${key}`">
      <figcaption>{{ t(`walk.plots.${key}`) }}</figcaption>
      <div :ref="(el) => setEl(key, el)" class="walk-plot-canvas" />
    </figure>
  </div>
</template>

<style scoped>
.walk-plots {
  display: grid;
  grid-template-columns: repeat(auto-fill, minmax(400px, 1fr));
  gap: 8px 12px;
  margin-top: 8px;
}
.walk-plot {
  margin: 0;
  border: 1px solid #d8dee6;
  border-radius: 6px;
  background: #fff;
  padding: 4px 6px 0;
}
.walk-plot figcaption {
  font-size: 13px;
  font-weight: 600;
  color: #334;
}
.walk-plot-canvas {
  width: 100%;
  height: 230px;
}
</style>
