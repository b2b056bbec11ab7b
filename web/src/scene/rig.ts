/**
 * The robot rig: every three.js object of the 3D view, built once from a result document and
 * mutated in place by {@link RobotRig.setPose}. No renderer, camera or DOM loop here (see
 * `RobotScene`), so the rig can be tested in Node. It places and poses the parts; their shapes
 * come from `geometry.ts`, their materials from `materials.ts`, their labels from `labels.ts`.
 *
 * All positions come from the engine's document (SPEC §6.3: O, φ, Q_i, K_i, P_i, α_i, β_i, p_c,
 * ZMP) and pass through the one model-to-view transform of `frame.ts`.
 */
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Group,
  Line,
  LineSegments,
  Material,
  Mesh,
  type MeshLambertMaterial,
  Object3D,
  RingGeometry,
  SphereGeometry,
  Vector3,
} from "three";
import type { CSS2DObject } from "three/examples/jsm/renderers/CSS2DRenderer.js";

import { COLORS, LEG_COLORS } from "../model/palette";
import { supportLegs } from "../model/polygon";
import type { InputBody } from "../model/document";
import type { ResultDoc, Vec3 } from "../model/result";
import { dirToView, pitchToViewQuaternion, toView, VIEW_SCALE } from "./frame";
import { axesObject, dynamicLine, linkGeometry, positionsGeometry, sectionWidth } from "./geometry";
import { instrumentLabelHtml, type LabelFactory, RigLabels } from "./labels";
import { hipOffsetF, instrumentBlockSize, PLATE_THICKNESS_MM, placedInstruments, sectionShape } from "./layout";
import {
  arcMaterial,
  arcRefMaterial,
  dashed,
  groundMarker,
  instrumentMaterial,
  legMaterial,
  line,
  solid,
} from "./materials";

/** Which groups of annotations are visible. */
export interface Annotations {
  /** Labels of O, Q_i, K_i, P_i. */
  points: boolean;
  /** Axes of ΣB, ΣF and ΣH_i with their labels. */
  frames: boolean;
  /** Arcs and labels of α_i and β_i. */
  angles: boolean;
  /** Names of the instruments. */
  instruments: boolean;
  /** Foot and ZMP trails. */
  trails: boolean;
}

export interface RigOptions {
  /** The design (SPEC §2.1); defaults to `result.input`. */
  design?: InputBody;
  /** Label factory; omit for no labels (e.g. in a headless test without DOM). */
  label?: LabelFactory;
  /** Displayed instrument names by key (e.g. translated); defaults to the key. */
  instrumentNames?: Record<string, string>;
  /** Initial visibility of the annotations. */
  annotations?: Partial<Annotations>;
}

const ARC_SEGMENTS = 24;
const ALPHA_RADIUS_MM = 110;
const BETA_RADIUS_MM = 80;
const GROUND_LIFT_MM = 1.5;
const DEG = Math.PI / 180;
const Y_UP = new Vector3(0, 1, 0);

interface LegParts {
  thigh: Mesh;
  shank: Mesh;
  joints: [Mesh, Mesh, Mesh];
  labels: [CSS2DObject | null, CSS2DObject | null, CSS2DObject | null];
  alphaArc: Line;
  alphaRef: Line;
  betaArc: Line;
  betaRef: Line;
  alphaLabel: CSS2DObject | null;
  betaLabel: CSS2DObject | null;
  trail: Line;
  material: MeshLambertMaterial;
}

/**
 * All meshes, lines and labels of one robot over one result document.
 *
 * Build once; call {@link setPose} per frame (it only writes positions, rotations, buffer
 * attributes and visibility); call {@link dispose} once at the end.
 */
export class RobotRig {
  /** The root of everything the rig draws (add it to a scene). */
  readonly root = new Group();
  /** The body group: at O with the pitch φ; its children are in ΣF. */
  readonly body = new Group();
  /** Number of samples of the time series. */
  readonly count: number;
  /** Index of the sample shown last. */
  index = -1;

  private readonly doc: ResultDoc;
  private readonly design: InputBody;
  private readonly tanTheta: number;
  private readonly normal: Vector3;
  private readonly legs: LegParts[] = [];
  private readonly labels: RigLabels;
  /** The instruments' name labels (de-overlapped on screen by the scene after each render). */
  readonly instrumentLabels: CSS2DObject[] = [];
  private readonly groups: Record<keyof Annotations, Object3D[]> = {
    points: [],
    frames: [],
    angles: [],
    instruments: [],
    trails: [],
  };
  private readonly oLabel: CSS2DObject | null;
  private readonly polyFill: Mesh;
  private readonly polyLine: Line;
  private readonly comMarker: Mesh;
  private readonly comDrop: Line;
  private readonly comBall: Mesh;
  private readonly zmpMarker: Mesh;
  private readonly zmpTrail: Line;
  private readonly exitMarker: Mesh | null;
  private readonly tmpA = new Vector3();
  private readonly tmpGround: Vec3 = [0, 0, 0];
  private annotations: Annotations;

  constructor(doc: ResultDoc, options: RigOptions = {}) {
    const ts = doc.timeseries;
    if (!ts || !Array.isArray(ts.t_s) || ts.t_s.length === 0) {
      throw new RangeError("result.timeseries must hold at least one sample (SPEC §6.3), got none");
    }
    this.doc = doc;
    this.design = options.design ?? doc.input;
    this.count = ts.t_s.length;
    const theta = this.design.slope_deg * DEG;
    this.tanTheta = Math.tan(theta);
    this.normal = dirToView([-Math.sin(theta), 0, Math.cos(theta)]);
    this.annotations = {
      points: true,
      frames: true,
      angles: true,
      instruments: true,
      trails: true,
      ...options.annotations,
    };
    this.labels = new RigLabels(options.label);
    const makeLabel: MakeLabel = (html, cls, group, parent) => {
      const obj = this.labels.make(html, cls, parent);
      if (obj) this.groups[group].push(obj);
      return obj;
    };

    this.root.name = "robot-rig";
    this.root.add(this.body);
    this.buildSlope();
    this.buildPlate(makeLabel, options.instrumentNames ?? {});
    this.buildFrames(makeLabel);
    this.oLabel = makeLabel("O", "label-point", "points", this.body);

    // Legs -----------------------------------------------------------------------------------
    const shape = sectionShape(this.design.legs.section);
    const { L1_mm, L2_mm } = this.design.legs;
    for (let leg = 1; leg <= 4; leg++) {
      const material = legMaterial(leg);
      const thigh = new Mesh(linkGeometry(shape, L1_mm), material);
      const shank = new Mesh(linkGeometry(shape, L2_mm), material);
      thigh.name = `thigh-${leg}`;
      shank.name = `shank-${leg}`;
      const jointGeo = new SphereGeometry(Math.max(sectionWidth(shape) * 0.75, 18) * VIEW_SCALE, 16, 12);
      const jointMat = solid(COLORS.joint);
      const joints = [0, 1, 2].map((k): Mesh => {
        const m: Mesh = new Mesh(jointGeo, jointMat);
        m.name = `${["hip", "knee", "foot"][k]}-${leg}`;
        return m;
      }) as [Mesh, Mesh, Mesh];
      this.root.add(thigh, shank, ...joints);
      const pointLabels = (["Q", "K", "P"] as const).map((p, k) =>
        makeLabel(`${p}<sub>${leg}</sub>`, "label-point", "points", joints[k]),
      ) as LegParts["labels"];

      const alphaArc = dynamicLine(ARC_SEGMENTS + 1, arcMaterial("alpha"));
      const betaArc = dynamicLine(ARC_SEGMENTS + 1, arcMaterial("beta"));
      const alphaRef = dynamicLine(2, arcRefMaterial("alpha"));
      const betaRef = dynamicLine(2, arcRefMaterial("beta"));
      this.root.add(alphaArc, betaArc, alphaRef, betaRef);
      this.groups.angles.push(alphaArc, betaArc, alphaRef, betaRef);
      const alphaLabel = makeLabel(`α<sub>${leg}</sub>`, "label-angle", "angles", this.root);
      const betaLabel = makeLabel(`β<sub>${leg}</sub>`, "label-angle", "angles", this.root);

      const trail = this.staticTrail(
        ts.foot_mm.map((feet) => feet[leg - 1]),
        LEG_COLORS[leg - 1],
        0,
      );
      this.legs.push({
        thigh,
        shank,
        joints,
        labels: pointLabels,
        alphaArc,
        alphaRef,
        betaArc,
        betaRef,
        alphaLabel,
        betaLabel,
        trail,
        material,
      });
    }

    // Ground markers: support polygon, CoM projection, ZMP ----------------------------------------
    this.polyFill = new Mesh(positionsGeometry(new Float32Array(6 * 3)), groundMarker(COLORS.polygon, 0.28));
    this.polyFill.name = "support-polygon";
    this.polyFill.frustumCulled = false;
    this.polyLine = dynamicLine(5, line(COLORS.polygon));
    this.polyLine.name = "support-polygon-outline";
    this.comMarker = this.groundDisc(new CircleGeometry(22 * VIEW_SCALE, 24), COLORS.com);
    this.comMarker.name = "com-projection";
    this.comBall = new Mesh(new SphereGeometry(24 * VIEW_SCALE, 16, 12), solid(COLORS.com));
    this.comBall.name = "com";
    this.comDrop = dynamicLine(2, dashed(COLORS.com, 0.02, 0.012));
    this.zmpMarker = this.groundDisc(new RingGeometry(14 * VIEW_SCALE, 30 * VIEW_SCALE, 24), COLORS.zmp);
    this.zmpMarker.name = "zmp";
    this.root.add(this.polyFill, this.polyLine, this.comBall, this.comDrop);
    const zmpPath = (ts.zmp_mm ?? []).map((p) => (p ? this.groundPoint(p, new Vector3(), 0.5) : null));
    this.zmpTrail = this.staticTrailFromView(zmpPath, COLORS.zmp);
    this.zmpTrail.name = "zmp-trail";
    const fe = doc.summary.first_exit;
    if (fe && fe.zmp_mm) {
      this.exitMarker = this.groundDisc(new RingGeometry(34 * VIEW_SCALE, 46 * VIEW_SCALE, 32), COLORS.exit);
      this.exitMarker.name = "first-exit";
      this.groundPoint(fe.zmp_mm, this.exitMarker.position, 2);
      this.exitMarker.visible = false;
    } else {
      this.exitMarker = null;
    }

    this.applyAnnotations();
    this.setPose(0);
  }

  /** Time of sample `index` [s]. */
  time(index: number): number {
    return this.doc.timeseries.t_s[clampIndex(index, this.count)];
  }

  /**
   * Index of the last sample at or before time t (binary search on `timeseries.t_s`).
   *
   * @param t - Time [s]; clamped to the series.
   */
  indexAtTime(t: number): number {
    const ts = this.doc.timeseries.t_s;
    if (t <= ts[0]) return 0;
    let lo = 0;
    let hi = ts.length - 1;
    if (t >= ts[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= t) lo = mid;
      else hi = mid;
    }
    return lo;
  }

  /** Rename the instrument labels (the language was switched). */
  setInstrumentNames(names: Record<string, string>): void {
    for (const lab of this.instrumentLabels) {
      const { key, cell } = lab.userData as { key: string; cell: number };
      lab.element.innerHTML = instrumentLabelHtml(names, key, cell);
    }
  }

  /** Show or hide groups of annotations. */
  setAnnotations(a: Partial<Annotations>): void {
    this.annotations = { ...this.annotations, ...a };
    this.applyAnnotations();
  }

  getAnnotations(): Annotations {
    return { ...this.annotations };
  }

  /**
   * Put the robot in the pose of sample `index` of the time series (series index, not `j`).
   * Mutates existing objects only.
   *
   * @param index - 0 … count-1 (clamped; fractions are rounded down).
   */
  setPose(index: number): void {
    const i = clampIndex(index, this.count);
    this.index = i;
    const ts = this.doc.timeseries;
    const pitch = ts.pitch_deg[i];
    const O = ts.body_center_mm[i];
    toView(O, this.body.position);
    pitchToViewQuaternion(pitch, this.body.quaternion);
    this.body.updateMatrixWorld();

    const unreachableLeg = this.doc.summary.unreachable && i === this.count - 1 ? this.doc.summary.unreachable.leg : 0;
    for (let leg = 1; leg <= 4; leg++) {
      const parts = this.legs[leg - 1];
      const Q = ts.hip_mm[i][leg - 1];
      const K = ts.knee_mm[i][leg - 1];
      const P = ts.foot_mm[i][leg - 1];
      this.placeLink(parts.thigh, Q, K);
      this.placeLink(parts.shank, K, P);
      toView(Q, parts.joints[0].position);
      toView(K, parts.joints[1].position);
      toView(P, parts.joints[2].position);
      const alpha = ts.alpha_deg[i][leg - 1] * DEG;
      const beta = ts.beta_deg[i][leg - 1] * DEG;
      this.writeArc(parts.alphaArc, parts.alphaRef, parts.alphaLabel, Q, 0, alpha, ALPHA_RADIUS_MM, pitch);
      this.writeArc(parts.betaArc, parts.betaRef, parts.betaLabel, K, alpha, alpha + beta, BETA_RADIUS_MM, pitch);
      parts.trail.geometry.setDrawRange(0, i + 1);
      parts.material.emissive.set(leg === unreachableLeg ? COLORS.unreachable : "#000000");
    }

    // Support polygon of this sample (SPEC §3.5), drawn on the slope under the feet.
    const legs = supportLegs(ts.swing_leg[i]);
    const ring = legs.map((leg) => ts.foot_mm[i][leg - 1]);
    const fillPos = this.polyFill.geometry.getAttribute("position") as BufferAttribute;
    const tris = ring.length === 4 ? [0, 1, 2, 0, 2, 3] : [0, 1, 2];
    tris.forEach((v, k) => {
      this.groundPoint(ring[v], this.tmpA, 1);
      fillPos.setXYZ(k, this.tmpA.x, this.tmpA.y, this.tmpA.z);
    });
    fillPos.needsUpdate = true;
    this.polyFill.geometry.setDrawRange(0, tris.length);
    const linePos = this.polyLine.geometry.getAttribute("position") as BufferAttribute;
    for (let k = 0; k <= ring.length; k++) {
      this.groundPoint(ring[k % ring.length], this.tmpA, 1.2);
      linePos.setXYZ(k, this.tmpA.x, this.tmpA.y, this.tmpA.z);
    }
    linePos.needsUpdate = true;
    this.polyLine.geometry.setDrawRange(0, ring.length + 1);

    // CoM, its vertical projection on the ground, and the ZMP.
    const c = ts.com_mm[i];
    toView(c, this.comBall.position);
    this.groundPoint(c, this.comMarker.position, 2);
    const dropPos = this.comDrop.geometry.getAttribute("position") as BufferAttribute;
    dropPos.setXYZ(0, this.comBall.position.x, this.comBall.position.y, this.comBall.position.z);
    dropPos.setXYZ(1, this.comMarker.position.x, this.comMarker.position.y, this.comMarker.position.z);
    dropPos.needsUpdate = true;
    this.comDrop.computeLineDistances();
    const z = ts.zmp_mm?.[i] ?? null;
    this.zmpMarker.visible = z !== null;
    if (z) this.groundPoint(z, this.zmpMarker.position, 2.5);
    this.zmpTrail.geometry.setDrawRange(0, i + 1);
    if (this.exitMarker) {
      const fe = this.doc.summary.first_exit!;
      this.exitMarker.visible = ts.sample_index[i] >= fe.sample_index;
    }
  }

  /** Foot, hip, knee and body positions of the whole series in view space, for framing. */
  bounds(): { min: Vector3; max: Vector3 } {
    const min = new Vector3(Infinity, Infinity, Infinity);
    const max = new Vector3(-Infinity, -Infinity, -Infinity);
    const ts = this.doc.timeseries;
    for (let i = 0; i < this.count; i++) {
      for (const p of [...ts.foot_mm[i], ...ts.hip_mm[i]]) {
        toView(p, this.tmpA);
        min.min(this.tmpA);
        max.max(this.tmpA);
      }
    }
    return { min, max };
  }

  /** A length that frames the robot [m]: the larger of l + L1 + L2 and w + L1 + L2. */
  robotSize(): number {
    const { length_mm: l, width_mm: w } = this.design.frame;
    const { L1_mm, L2_mm } = this.design.legs;
    return (Math.max(l, w) + L1_mm + L2_mm) * VIEW_SCALE;
  }

  /**
   * The camera's point of interest at sample `index` [m]: halfway between O and the ground
   * vertically below it, so the whole robot (plate and feet) is centred.
   */
  viewTarget(index: number, out: Vector3 = new Vector3()): Vector3 {
    const O = this.doc.timeseries.body_center_mm[clampIndex(index, this.count)];
    return toView([O[0], O[1], (O[2] + O[0] * this.tanTheta) / 2], out);
  }

  /** View position of the body centre O at sample `index` [m]. */
  bodyCenter(index: number, out: Vector3 = new Vector3()): Vector3 {
    return toView(this.doc.timeseries.body_center_mm[clampIndex(index, this.count)], out);
  }

  /** Free every geometry and material, and remove every label element from the DOM. */
  dispose(): void {
    const geometries = new Set<BufferGeometry>();
    const materials = new Set<Material>();
    this.root.traverse((obj) => {
      const m = obj as Mesh;
      if (m.geometry) geometries.add(m.geometry as BufferGeometry);
      if (m.material) (Array.isArray(m.material) ? m.material : [m.material]).forEach((x) => materials.add(x));
    });
    geometries.forEach((g) => g.dispose());
    materials.forEach((m) => m.dispose());
    this.labels.dispose();
    this.root.removeFromParent();
    this.root.clear();
  }

  // ---------------------------------------------------------------------------------------------

  private applyAnnotations(): void {
    for (const key of Object.keys(this.groups) as (keyof Annotations)[]) {
      for (const obj of this.groups[key]) obj.visible = this.annotations[key];
    }
  }

  /** Ground point under (x, y): on the slope z = x tanθ, lifted `liftMm` along its normal. */
  private groundPoint(p: ArrayLike<number>, out: Vector3, liftMm = GROUND_LIFT_MM): Vector3 {
    this.tmpGround[0] = p[0];
    this.tmpGround[1] = p[1];
    this.tmpGround[2] = p[0] * this.tanTheta;
    return toView(this.tmpGround, out).addScaledVector(this.normal, liftMm * VIEW_SCALE);
  }

  private groundDisc(geometry: BufferGeometry, color: string): Mesh {
    const m = new Mesh(geometry, groundMarker(color));
    // Circle/Ring geometries lie in their local xy plane: turn their +z onto the slope normal.
    m.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), this.normal);
    this.root.add(m);
    return m;
  }

  private placeLink(mesh: Mesh, from: Vec3, to: Vec3): void {
    toView(from, mesh.position);
    toView(to, this.tmpA).sub(mesh.position).normalize();
    mesh.quaternion.setFromUnitVectors(Y_UP, this.tmpA);
  }

  /**
   * Write an angle arc about `center` in the leg plane, from direction s0 to s1, where a leg-plane
   * direction at angle s from -Z_F is ᶠu(s) = (-sin s, 0, -cos s) (SPEC §3.3 sense), turned into ΣB
   * with ᴮ_F R = Rot(Y, -φ). Also the dashed reference ray along u(s0) and the label at mid-arc.
   */
  private writeArc(
    arc: Line,
    ref: Line,
    label: CSS2DObject | null,
    center: Vec3,
    s0: number,
    s1: number,
    radius: number,
    pitchDeg: number,
  ): void {
    const phi = pitchDeg * DEG;
    const cp = Math.cos(phi);
    const sp = Math.sin(phi);
    // Rot(Y, -φ) applied to (ux, 0, uz): (cosφ ux - sinφ uz, 0, sinφ ux + cosφ uz).
    const point = (s: number, r: number, out: Vector3) => {
      const ux = -Math.sin(s) * r;
      const uz = -Math.cos(s) * r;
      return toView([center[0] + cp * ux - sp * uz, center[1], center[2] + sp * ux + cp * uz], out);
    };
    const pos = arc.geometry.getAttribute("position") as BufferAttribute;
    for (let k = 0; k <= ARC_SEGMENTS; k++) {
      point(s0 + ((s1 - s0) * k) / ARC_SEGMENTS, radius, this.tmpA);
      pos.setXYZ(k, this.tmpA.x, this.tmpA.y, this.tmpA.z);
    }
    pos.needsUpdate = true;
    const rp = ref.geometry.getAttribute("position") as BufferAttribute;
    toView(center, this.tmpA);
    rp.setXYZ(0, this.tmpA.x, this.tmpA.y, this.tmpA.z);
    point(s0, radius * 1.6, this.tmpA);
    rp.setXYZ(1, this.tmpA.x, this.tmpA.y, this.tmpA.z);
    rp.needsUpdate = true;
    ref.computeLineDistances();
    if (label) point((s0 + s1) / 2, radius * 1.25, label.position);
  }

  private buildSlope(): void {
    const ts = this.doc.timeseries;
    let xmin = Infinity;
    let xmax = -Infinity;
    for (const feet of ts.foot_mm)
      for (const p of feet) {
        xmin = Math.min(xmin, p[0]);
        xmax = Math.max(xmax, p[0]);
      }
    for (const s of this.doc.summary.stages ?? []) {
      for (const p of [s.swing_foot_end_mm, s.body_target_mm])
        if (p) {
          xmin = Math.min(xmin, p[0]);
          xmax = Math.max(xmax, p[0]);
        }
    }
    const pad = 450;
    const x0 = Math.floor((xmin - pad) / 100) * 100;
    const x1 = Math.ceil((xmax + pad) / 100) * 100;
    const halfW = Math.ceil((this.design.frame.width_mm / 2 + pad) / 100) * 100;
    const corner = (x: number, y: number) => toView([x, y, x * this.tanTheta]);
    const c = [corner(x0, halfW), corner(x0, -halfW), corner(x1, -halfW), corner(x1, halfW)];
    const geo = positionsGeometry([0, 1, 2, 0, 2, 3].flatMap((k) => [c[k].x, c[k].y, c[k].z]));
    geo.computeVertexNormals();
    const slope = new Mesh(geo, solid(COLORS.slope, true));
    slope.name = "slope";
    // Grid lines every 100 mm of x and y, drawn on the slope surface.
    const lines: number[] = [];
    const lift = this.normal.clone().multiplyScalar(0.5 * VIEW_SCALE);
    const push = (a: Vector3, b: Vector3) =>
      lines.push(a.x + lift.x, a.y + lift.y, a.z + lift.z, b.x + lift.x, b.y + lift.y, b.z + lift.z);
    for (let x = x0; x <= x1; x += 100) push(corner(x, -halfW), corner(x, halfW));
    for (let y = -halfW; y <= halfW; y += 100) push(corner(x0, y), corner(x1, y));
    const grid = new LineSegments(positionsGeometry(lines), line(COLORS.slopeGrid, 0.35));
    grid.name = "slope-grid";
    this.root.add(slope, grid);
  }

  private buildPlate(makeLabel: MakeLabel, names: Record<string, string>): void {
    const { length_mm: l, width_mm: w } = this.design.frame;
    const d = PLATE_THICKNESS_MM;
    // The plate in ΣF: x along l, y along w, z along d; through toView's axis permutation the box
    // extents are (l, d, w) on the view axes (x, y, z).
    const size = dirToView([l, w, d], VIEW_SCALE);
    const plate = new Mesh(new BoxGeometry(Math.abs(size.x), Math.abs(size.y), Math.abs(size.z)), solid(COLORS.plate));
    plate.name = "frame-plate";
    this.body.add(plate);
    // Cell outlines of the 3×3 grid on the top face.
    const top = d / 2 + 0.3;
    const lines: number[] = [];
    const push = (a: Vec3, b: Vec3) => {
      const A = toView(a);
      const B = toView(b);
      lines.push(A.x, A.y, A.z, B.x, B.y, B.z);
    };
    for (const f of [-0.5, -1 / 6, 1 / 6, 0.5]) {
      push([f * l, -w / 2, top], [f * l, w / 2, top]);
      push([-l / 2, f * w, top], [l / 2, f * w, top]);
    }
    const cells = new LineSegments(positionsGeometry(lines), line(COLORS.frameGrid));
    cells.name = "frame-grid";
    this.body.add(cells);
    for (const inst of placedInstruments(this.design)) {
      const e = instrumentBlockSize(inst.key, l, w);
      const block = new Mesh(
        new BoxGeometry(e * VIEW_SCALE, e * VIEW_SCALE, e * VIEW_SCALE),
        instrumentMaterial(inst.key),
      );
      block.name = `instrument-${inst.cell}-${inst.key}`;
      toView([inst.centerF[0], inst.centerF[1], d / 2 + e / 2], block.position);
      this.body.add(block);
      const lab = makeLabel(instrumentLabelHtml(names, inst.key, inst.cell), "label-instrument", "instruments", block);
      if (lab) {
        lab.userData = { key: inst.key, cell: inst.cell };
        lab.position.set(0, (e / 2 + 10) * VIEW_SCALE, 0);
        lab.center.set(0.5, 1);
        this.instrumentLabels.push(lab);
      }
    }
  }

  private buildFrames(makeLabel: MakeLabel): void {
    const { length_mm: l, width_mm: w } = this.design.frame;
    const frames: [string, Object3D, Vec3, number][] = [
      ["B", this.root, [0, 0, 0], 260],
      ["F", this.body, [0, 0, 0], 180],
    ];
    for (let leg = 1; leg <= 4; leg++) frames.push([`H<sub>${leg}</sub>`, this.body, hipOffsetF(leg, l, w), 110]);
    for (const [name, parent, origin, len] of frames) {
      const axes = axesObject(origin, len);
      axes.name = `axes-${name.replace(/<\/?sub>/g, "")}`;
      parent.add(axes);
      this.groups.frames.push(axes);
      (["X", "Y", "Z"] as const).forEach((a, k) => {
        const tip: Vec3 = [origin[0], origin[1], origin[2]];
        tip[k] += len * 1.08;
        const lab = makeLabel(
          `${a}<sub>${name.replace(/<\/?sub>/g, "")}</sub>`,
          `label-axis label-axis-${a.toLowerCase()}`,
          "frames",
          parent,
        );
        if (lab) {
          toView(tip, lab.position);
          lab.center.set(0.5, 0.5);
        }
      });
    }
  }

  private staticTrail(points: Vec3[], color: string, liftMm: number): Line {
    return this.staticTrailFromView(
      points.map((p) => toView(p).addScaledVector(this.normal, liftMm * VIEW_SCALE)),
      color,
    );
  }

  /** A trail through view points (null points repeat the previous one), drawn up to the pose. */
  private staticTrailFromView(points: (Vector3 | null)[], color: string): Line {
    const arr = new Float32Array(Math.max(points.length, 1) * 3);
    let last: Vector3 | null = points.find((p) => p !== null) ?? new Vector3();
    points.forEach((p, k) => {
      if (p) last = p;
      arr[3 * k] = last!.x;
      arr[3 * k + 1] = last!.y;
      arr[3 * k + 2] = last!.z;
    });
    const trail = new Line(positionsGeometry(arr), line(color, 0.85));
    trail.frustumCulled = false;
    this.root.add(trail);
    this.groups.trails.push(trail);
    return trail;
  }
}

type MakeLabel = (html: string, cls: string, group: keyof Annotations, parent: Object3D) => CSS2DObject | null;

function clampIndex(index: number, count: number): number {
  if (!Number.isFinite(index)) return 0;
  return Math.min(Math.max(Math.floor(index), 0), count - 1);
}
