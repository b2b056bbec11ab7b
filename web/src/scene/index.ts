/** The 3D view of the robot (three.js only, no Vue). */
export { RobotScene, type RobotSceneOptions } from './RobotScene'
export { supportLegs, QUAD_ORDER } from './polygon'
export { RobotRig, domLabel, type Annotations, type RigOptions, type LabelFactory } from './rig'
export { toView, fromView, dirToView, pitchToViewQuaternion, rigidToView, VIEW_SCALE } from './frame'
export { cellCenterF, hipOffsetF, sectionShape, placedInstruments, GRID_ORIENTATION, PLATE_THICKNESS_MM } from './layout'
export { LEG_COLORS, COLORS, INSTRUMENT_COLORS } from './palette'
export type * from './types'
