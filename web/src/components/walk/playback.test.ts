import { describe, expect, it } from 'vitest'

import en from './messages'
import { advance, play } from './playback'

describe('playback clock', () => {
  it('advances simulated time by wall time × speed', () => {
    expect(advance({ time: 10, playing: true }, 100, 1, 80).time).toBeCloseTo(10.1, 12)
    expect(advance({ time: 10, playing: true }, 100, 32, 80).time).toBeCloseTo(13.2, 12)
    expect(advance({ time: 10, playing: true }, 100, 0.25, 80).time).toBeCloseTo(10.025, 12)
  })

  it('clamps the speed to 0.25×–32× and long frames to 250 ms', () => {
    expect(advance({ time: 0, playing: true }, 100, 1000, 80).time).toBeCloseTo(3.2, 12)
    expect(advance({ time: 0, playing: true }, 100, 0, 80).time).toBeCloseTo(0.025, 12)
    expect(advance({ time: 0, playing: true }, 5000, 1, 80).time).toBeCloseTo(0.25, 12)
  })

  it('stops at the end of the series and restarts from the start', () => {
    const end = advance({ time: 79.99, playing: true }, 100, 1, 80)
    expect(end).toEqual({ time: 80, playing: false })
    expect(advance(end, 100, 1, 80)).toBe(end)
    expect(play(end, 80)).toEqual({ time: 0, playing: true })
    expect(play({ time: 12, playing: false }, 80)).toEqual({ time: 12, playing: true })
  })
})

describe('walk messages', () => {
  const keys = (o: unknown, p = ''): string[] =>
    typeof o === 'object' && o !== null
      ? Object.entries(o).flatMap(([k, v]) => keys(v, p ? `${p}.${k}` : k))
      : [p]
  it('has the same keys in zh-CN and English, all under walk.*', () => {
    const zh = keys(en['zh-CN'])
    expect(zh.length).toBeGreaterThan(60)
    expect(keys(en.en)).toEqual(zh)
    expect(zh.every((k) => k.startsWith('walk.'))).toBe(true)
    for (const label of ['INIT', 'SU1', 'BL', 'SU2', 'BR', 'SU3', 'FL', 'SU4', 'FR']) expect(zh).toContain(`walk.phases.${label}`)
  })
})
