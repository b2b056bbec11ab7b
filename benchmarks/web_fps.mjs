#!/usr/bin/env node
// Frames per second of the 3D walk (issue #3 benchmark; target ≥ 30 fps).
//
//   node benchmarks/web_fps.mjs [--url http://host:port] [--seconds 5] [--speed 1] [--fixture example2]
//
// Serves web/ with Vite's dev server (unless --url points at a running one), opens the walk-panel
// harness (web/scene-harness.html: WalkPanel on the SPEC §7.2 result, timeseries_stride 10) at
// 1366×768 in Debian's /usr/bin/chromium (headless, software WebGL), presses play at the given
// speed, lets the view settle for --warmup seconds (2; the dynamic resolution finds its level), then
// counts requestAnimationFrame callbacks in 1-s windows over --seconds (5) while the robot walks.
// Prints the per-window rates and their median as JSON; exits 1 if the view never rendered.
import { createRequire } from 'node:module'
import { dirname, join } from 'node:path'
import { fileURLToPath, pathToFileURL } from 'node:url'

const here = dirname(fileURLToPath(import.meta.url))
const webDir = join(here, '..', 'web')
const requireWeb = createRequire(join(webDir, 'package.json'))

const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []),
)
const seconds = Number(args.seconds ?? 5)
const speed = String(args.speed ?? '1')
const warmup = Number(args.warmup ?? 2)
const fixture = args.fixture ?? 'example2'
const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync',
]

let server = null
let base = args.url
if (!base) {
  const vite = await import(pathToFileURL(requireWeb.resolve('vite')).href)
  server = await vite.createServer({ root: webDir, configFile: join(webDir, 'vite.config.ts'), logLevel: 'error', server: { host: '127.0.0.1', port: 0, strictPort: false } })
  await server.listen()
  base = server.resolvedUrls.local[0].replace(/\/$/, '')
}

const { chromium } = requireWeb('playwright-core')
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS })
let exitCode = 0
try {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } })
  const errors = []
  page.on('pageerror', (e) => errors.push(e.message))
  await page.goto(`${base}/scene-harness.html?fixture=${fixture}&locale=en`, { waitUntil: 'load' })
  await page.waitForSelector('[data-testid="walk-play"]', { timeout: 60_000 })
  const webgl = await page.evaluate(() => !document.querySelector('.walk-webgl-error'))
  await page.selectOption('[data-testid="walk-speed"]', speed)
  await page.waitForTimeout(1000) // let shaders compile and charts settle
  await page.click('[data-testid="walk-play"]')
  await page.waitForTimeout(warmup * 1000)
  const result = await page.evaluate(async (windowS) => {
    const windows = []
    let frames = 0
    let t0 = performance.now()
    const t1 = t0
    const phaseEl = document.querySelector('[data-testid="walk-phase"]')
    const phases = new Set()
    await new Promise((resolve) => {
      const tick = (now) => {
        frames++
        phases.add(phaseEl?.getAttribute('data-phase'))
        if (now - t0 >= 1000) {
          windows.push((frames * 1000) / (now - t0))
          frames = 0
          t0 = now
        }
        if (windows.length >= windowS) resolve()
        else requestAnimationFrame(tick)
      }
      requestAnimationFrame(tick)
    })
    const scrubber = document.querySelector('[data-testid="walk-scrubber"]')
    const triangles = Math.max(0, ...[...document.querySelectorAll('canvas')].map((c) => Number(c.dataset.triangles ?? 0)))
    return { triangles, windows, elapsed_s: (performance.now() - t1) / 1000, index: Number(scrubber?.value ?? 0), phases: [...phases] }
  }, seconds)
  const sorted = [...result.windows].sort((a, b) => a - b)
  const median = sorted.length % 2 ? sorted[(sorted.length - 1) / 2] : (sorted[sorted.length / 2 - 1] + sorted[sorted.length / 2]) / 2
  const report = {
    benchmark: 'web_fps',
    viewport: '1366x768',
    fixture,
    speed: Number(speed),
    warmup_s: warmup,
    webgl,
    windows_fps: result.windows.map((x) => Math.round(x * 10) / 10),
    median_fps: Math.round(median * 10) / 10,
    triangles_per_frame: result.triangles,
    target_fps: 30,
    samples_advanced: result.index,
    phases_seen: result.phases,
    page_errors: errors,
  }
  console.log(JSON.stringify(report, null, 2))
  console.log(`median fps: ${report.median_fps} (target >= 30)`)
  if (!webgl || result.index === 0) exitCode = 1
} finally {
  await browser.close()
  if (server) await server.close()
}
process.exit(exitCode)
