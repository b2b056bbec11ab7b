<script setup lang="ts">
// The design explorer (issue 10): where the student's layout ranks among all layouts of its
// design, the best ones drawn on the 3×3 grid (row 1 at the front, column 1 on the left, SPEC
// §3.6), the distribution of s̄ and the sensitivity sweeps. The server refuses it before the
// attempt is finished; `view` may also be given directly (a teacher's class design).
import { BarChart } from "echarts/charts";
import { computed, nextTick, onBeforeUnmount, onMounted, ref, watch } from "vue";
import { useI18n } from "vue-i18n";
import { attemptExplorer, type ExplorerRow, type ExplorerView } from "../../api/explorer";
import type { AttemptInfo } from "../../api/index";
import { echarts, type ECharts } from "../../charts/echarts";
import { INSTRUMENTS, type InstrumentKey } from "../../model/catalog";
import { badgeStyle } from "../steps/badge";
import { messages } from "./messages";

echarts.use([BarChart]);

const props = defineProps<{ attempt?: AttemptInfo | null; view?: ExplorerView | null }>();
const { t, n, locale } = useI18n({ useScope: "local", messages, inheritLocale: true });

const data = ref<ExplorerView | null>(props.view ?? null);
const error = ref<string | null>(null);
const distEl = ref<HTMLDivElement | null>(null);
const sweepEls = ref<HTMLDivElement[]>([]);
const charts: ECharts[] = [];

async function load(): Promise<void> {
  if (props.view || !props.attempt) return;
  try {
    data.value = await attemptExplorer(props.attempt);
  } catch (e) {
    const err = e as { message?: string; message_en?: string };
    error.value = (locale.value === "en" ? err.message_en : err.message) ?? String(e);
  }
}

const fmt = (x: number | null | undefined, d = 4) => (x === null || x === undefined ? "—" : x.toFixed(d));
const own = computed(() => data.value?.own ?? null);
const sweepKeys = computed(() => Object.keys(data.value?.sweeps ?? {}));

function cells(row: ExplorerRow): { cell: number; key: InstrumentKey | null }[] {
  return Array.from({ length: 9 }, (_, i) => ({
    cell: i + 1,
    key: (row.layout[String(i + 1)] as InstrumentKey) ?? null,
  }));
}
const label = (key: InstrumentKey) => (locale.value === "en" ? INSTRUMENTS[key].en : INSTRUMENTS[key].zh);

function draw(): void {
  charts.splice(0).forEach((c) => c.dispose());
  const v = data.value;
  if (!v) return;
  if (distEl.value && v.distribution) {
    const { edges, counts } = v.distribution;
    const mids = counts.map((_, i) => (edges[i] + edges[i + 1]) / 2);
    const c = echarts.init(distEl.value);
    const ownBin = own.value?.s_bar != null ? mids.findIndex((_, i) => own.value!.s_bar! <= edges[i + 1]) : -1;
    c.setOption({
      animation: false,
      grid: { left: 50, right: 16, top: 24, bottom: 36 },
      xAxis: { type: "category", name: t("distX"), data: mids.map((m) => m.toFixed(3)), axisLabel: { interval: 7 } },
      yAxis: { type: "value", name: t("distY") },
      series: [
        {
          type: "bar",
          data: counts.map((y, i) => ({ value: y, itemStyle: { color: i === ownBin ? "#dc2626" : "#60a5fa" } })),
          markPoint:
            ownBin >= 0
              ? { data: [{ coord: [ownBin, counts[ownBin]], value: t("yours") }], symbolSize: 44 }
              : undefined,
        },
      ],
    });
    charts.push(c);
  }
  sweepKeys.value.forEach((key, i) => {
    const el = sweepEls.value[i];
    if (!el) return;
    const pts = v.sweeps[key];
    const c = echarts.init(el);
    c.setOption({
      animation: false,
      title: { text: t(`sweepKeys.${key.replace(/\./g, "_")}`), textStyle: { fontSize: 12 }, left: "center" },
      grid: { left: 46, right: 12, top: 30, bottom: 28 },
      tooltip: { trigger: "axis" },
      xAxis: { type: "value", min: "dataMin", max: "dataMax" },
      yAxis: { type: "value", name: "s̄", scale: true },
      series: [
        {
          type: "line",
          name: "s̄",
          data: pts.map((p) => [p.value, p.s_bar ?? null]),
          connectNulls: false,
          symbolSize: 6,
        },
        {
          type: "scatter",
          name: t("fell"),
          symbol: "triangle",
          symbolSize: 11,
          itemStyle: { color: "#dc2626" },
          data: pts
            .filter((p) => p.status === "fell")
            .map((p) => [p.value, Math.min(...pts.filter((q) => q.s_bar != null).map((q) => q.s_bar as number), 1)]),
        },
      ],
    });
    charts.push(c);
  });
}

watch(data, async () => {
  await nextTick();
  draw();
});
watch(locale, () => draw());
onMounted(async () => {
  await load();
  await nextTick();
  draw();
});
onBeforeUnmount(() => charts.splice(0).forEach((c) => c.dispose()));
</script>

<template>
  <section class="explorer" data-testid="explorer">
    <h3>{{ t("title") }}</h3>
    <p v-if="error" class="error" data-testid="explorer-error">{{ t("error", { msg: error }) }}</p>
    <p v-else-if="!data" data-testid="explorer-loading">{{ t("loading") }}</p>
    <template v-else>
      <p data-testid="explorer-summary">
        {{
          t("summary", {
            layouts: data.layouts,
            distinct: data.distinct,
            completed: data.counts.completed,
            fell: data.counts.fell,
          })
        }}
      </p>
      <p v-if="own && own.status === 'completed'" class="own" data-testid="explorer-own" :data-rank="own.rank">
        {{ t("own", { rank: own.rank, distinct: data.distinct, s: fmt(own.s_bar), better: own.layouts_better }) }}
      </p>
      <p v-else-if="own && own.first_exit" class="own" data-testid="explorer-own" :data-rank="own.rank">
        {{
          t("ownFell", {
            phase: own.first_exit.phase_label,
            t: n(own.first_exit.t_s),
            rank: own.rank,
            distinct: data.distinct,
          })
        }}
      </p>
      <h4>
        {{ t("best") }} <small class="front">{{ t("front") }}</small>
      </h4>
      <div class="best" data-testid="explorer-best">
        <figure v-for="row in data.best" :key="row.rank" class="layout" :data-testid="`explorer-best-${row.rank}`">
          <div
            class="grid"
            role="img"
            :aria-label="
              cells(row)
                .filter((c) => c.key)
                .map((c) => `${c.cell}: ${label(c.key!)}`)
                .join('; ')
            "
          >
            <div
              v-for="c in cells(row)"
              :key="c.cell"
              class="cell"
              :class="{ filled: c.key }"
              :style="c.key ? badgeStyle(INSTRUMENTS[c.key].color) : {}"
              :title="c.key ? label(c.key) : String(c.cell)"
            >
              {{ c.key ? INSTRUMENTS[c.key].icon : "" }}
            </div>
          </div>
          <figcaption>
            #{{ row.rank }} · s̄ {{ fmt(row.s_bar)
            }}<span v-if="row.count > 1"> · {{ t("count", { n: row.count }) }}</span>
          </figcaption>
        </figure>
      </div>
      <h4>{{ t("distribution") }}</h4>
      <div ref="distEl" class="chart" data-testid="explorer-distribution" />
      <h4>{{ t("sweeps") }}</h4>
      <div class="sweeps">
        <div
          v-for="key in sweepKeys"
          :key="key"
          ref="sweepEls"
          class="chart small"
          :data-testid="`explorer-sweep-${key}`"
        />
      </div>
    </template>
  </section>
</template>

<style scoped>
.explorer {
  margin-top: 1.5rem;
}
.own {
  font-weight: 600;
}
.front {
  font-weight: 400;
  color: #475569;
}
.best {
  display: flex;
  flex-wrap: wrap;
  gap: 0.8rem;
}
.layout {
  margin: 0;
  text-align: center;
  font-size: 0.8rem;
}
.grid {
  display: grid;
  grid-template-columns: repeat(3, 2rem);
  grid-template-rows: repeat(3, 2rem);
  gap: 2px;
  border: 2px solid #475569;
  border-top-width: 5px;
  padding: 2px;
  background: #f1f5f9;
}
.cell {
  display: flex;
  align-items: center;
  justify-content: center;
  font-size: 0.6rem;
  color: #fff;
  border-radius: 3px;
  background: #e2e8f0;
}
.chart {
  width: 100%;
  height: 260px;
}
.sweeps {
  display: grid;
  grid-template-columns: repeat(auto-fill, minmax(280px, 1fr));
  gap: 0.5rem;
}
.chart.small {
  height: 220px;
}
</style>
