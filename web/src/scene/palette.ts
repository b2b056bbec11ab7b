/**
 * Colours shared by the 3D view and the plots (plain constants, no three.js), so that a leg or a
 * marker has the same colour everywhere. Leg i at index i-1 (1 FL, 2 BL, 3 FR, 4 BR).
 */
export const LEG_COLORS = ['#d1495b', '#2e86ab', '#edae49', '#3c8d5a'] as const

export const COLORS = {
  plate: '#9aa5b1',
  slope: '#c9b79c',
  slopeGrid: '#8c7b64',
  polygon: '#2a9d8f',
  com: '#222222',
  zmp: '#e63946',
  exit: '#ff0000',
  axisX: '#d62828',
  axisY: '#2a9d2a',
  axisZ: '#1d4ed8',
  arcAlpha: '#7b2cbf',
  arcBeta: '#c2185b',
  joint: '#333333',
  unreachable: '#ff00aa',
} as const

/** Instrument colours by key (SPEC §2.3). */
export const INSTRUMENT_COLORS: Readonly<Record<string, string>> = {
  camera: '#4361ee',
  mass_spectrometer: '#f72585',
  robotic_arm: '#ff9f1c',
  solar_panel: '#1b998b',
  radio_antenna: '#8338ec',
}
