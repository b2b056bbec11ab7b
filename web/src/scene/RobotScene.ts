/**
 * The 3D view: a {@link RobotRig} in a three.js scene with a WebGL renderer, a CSS2D label
 * renderer, lights, a perspective camera and OrbitControls. No Vue: the walk panel owns the
 * animation loop and calls {@link RobotScene.setPose} and {@link RobotScene.render}.
 */
import {
  AmbientLight,
  Color,
  DirectionalLight,
  HemisphereLight,
  PerspectiveCamera,
  Scene,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { CSS2DRenderer } from "three/examples/jsm/renderers/CSS2DRenderer.js";

import { declutterOffsets, type ScreenBox } from "./declutter";
import { dirToView, toView } from "./frame";
import { GhostRobot, type GhostSeries } from "./ghost";
import { domLabel } from "./labels";
import { type Annotations, RobotRig, type RigOptions } from "./rig";
import type { InputBody } from "../model/document";
import type { ResultDoc } from "../model/result";

export interface RobotSceneOptions {
  /** The canvas the WebGL renderer draws into. */
  canvas: HTMLCanvasElement;
  /** An element laid over the canvas (same box) that receives the CSS2D labels. */
  labelHost: HTMLElement;
  /** The design; defaults to `result.input`. */
  design?: InputBody;
  /** Displayed instrument names by key. */
  instrumentNames?: Record<string, string>;
  /** Initial visibility of annotations. */
  annotations?: Partial<Annotations>;
  /** Keep the camera target on the body centre as it moves (default true). */
  follow?: boolean;
  /** Device pixel ratio cap (default 2). */
  maxPixelRatio?: number;
  /** Background colour (default light grey-blue). */
  background?: string;
  /** Multisample anti-aliasing (default false: it triples the cost of software WebGL). */
  antialias?: boolean;
  /** Camera distance in robot sizes (l + L1 + L2) (default 1.1). */
  cameraDistance?: number;
}

/** A renderable 3D view of one result document. */
export class RobotScene {
  readonly scene = new Scene();
  readonly camera: PerspectiveCamera;
  readonly renderer: WebGLRenderer;
  readonly labelRenderer: CSS2DRenderer;
  readonly controls: OrbitControls;
  readonly rig: RobotRig;
  follow: boolean;
  cameraDistance: number;

  /** Current drawing-buffer pixel ratio (lowered by {@link adapt} on a slow machine). */
  pixelRatio: number;
  private readonly maxPixelRatio: number;
  private readonly minPixelRatio = 0.5;
  private frameMsAvg = 16.7;
  private framesSinceAdapt = 0;
  private width = 0;
  private height = 0;
  private readonly labelHost: HTMLElement;
  private labelSizes = new WeakMap<HTMLElement, [number, number]>();
  private readonly lastTarget = new Vector3();
  private readonly tmp = new Vector3();
  private disposed = false;
  private readonly doc: ResultDoc;

  constructor(doc: ResultDoc, options: RobotSceneOptions) {
    const { canvas, labelHost } = options;
    this.doc = doc;
    this.labelHost = labelHost;
    this.follow = options.follow ?? true;
    this.cameraDistance = options.cameraDistance ?? 1.1;
    this.renderer = new WebGLRenderer({
      canvas,
      antialias: options.antialias ?? false,
      powerPreference: "high-performance",
    });
    this.maxPixelRatio = Math.min(globalThis.devicePixelRatio || 1, options.maxPixelRatio ?? 2);
    this.pixelRatio = this.maxPixelRatio;
    this.renderer.setPixelRatio(this.pixelRatio);
    this.scene.background = new Color(options.background ?? "#eef2f6");

    this.labelRenderer = new CSS2DRenderer();
    const el = this.labelRenderer.domElement;
    el.style.position = "absolute";
    el.style.inset = "0";
    el.style.pointerEvents = "none";
    labelHost.appendChild(el);

    const rigOptions: RigOptions = {
      design: options.design,
      label: domLabel,
      instrumentNames: options.instrumentNames,
      annotations: options.annotations,
    };
    this.rig = new RobotRig(doc, rigOptions);
    this.scene.add(this.rig.root);

    this.scene.add(new HemisphereLight("#ffffff", "#8a7f70", 1.6));
    this.scene.add(new AmbientLight("#ffffff", 0.35));
    const sun = new DirectionalLight("#ffffff", 2.2);
    sun.position.copy(dirToView([0.6, 0.9, 1.6]));
    this.scene.add(sun);

    this.camera = new PerspectiveCamera(40, 16 / 9, 0.02, 60);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.resetCamera();
    const w = canvas.clientWidth || canvas.width || 800;
    const h = canvas.clientHeight || canvas.height || 450;
    this.resize(w, h);
  }

  /**
   * Camera from the robot's front-left, above, looking at the body centre of the current pose,
   * at a distance that frames the robot (its length plus two legs) with some ground around it.
   */
  resetCamera(): void {
    const target = this.rig.viewTarget(Math.max(this.rig.index, 0));
    this.controls.target.copy(target);
    this.lastTarget.copy(target);
    const dir = dirToView([0.5, 1.25, 0.62]).normalize();
    this.camera.position.copy(target).addScaledVector(dir, this.framingDistance(target));
    this.camera.lookAt(target);
    this.controls.update();
  }

  /**
   * Camera distance [m] at which the sphere around `target` through every joint of the current
   * pose (hips, knees, feet, body centre; +15 % for the plate and the instruments) fits the
   * narrower of the two fields of view, times `cameraDistance` (issue 9: a small robot on a steep
   * slope was cropped by a distance from the design's sizes alone).
   */
  private framingDistance(target: Vector3): number {
    const ts = this.doc.timeseries;
    const n = ts.t_s?.length ?? 0;
    const size = this.rig.robotSize();
    if (!n || !ts.hip_mm || !ts.foot_mm || !ts.knee_mm) return size * this.cameraDistance;
    const i = Math.min(Math.max(this.rig.index, 0), n - 1);
    let r = 0;
    const p = new Vector3();
    for (const pts of [ts.hip_mm[i], ts.knee_mm[i], ts.foot_mm[i], [ts.body_center_mm[i]]]) {
      for (const q of pts) r = Math.max(r, toView(q, p).distanceTo(target));
    }
    r *= 1.15;
    const vfov = (this.camera.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    return Math.max((r / Math.sin(Math.min(vfov, hfov) / 2)) * this.cameraDistance, 0.2);
  }

  /** Show the pose of series sample `index`; moves the camera with the body when following. */
  setPose(index: number): void {
    this.rig.setPose(index);
    if (this.follow) {
      this.rig.viewTarget(this.rig.index, this.tmp);
      const dx = this.tmp.x - this.lastTarget.x;
      const dy = this.tmp.y - this.lastTarget.y;
      const dz = this.tmp.z - this.lastTarget.z;
      this.camera.position.x += dx;
      this.camera.position.y += dy;
      this.camera.position.z += dz;
      this.controls.target.copy(this.tmp);
      this.lastTarget.copy(this.tmp);
    }
  }

  setAnnotations(a: Partial<Annotations>): void {
    this.rig.setAnnotations(a);
  }

  /** Resize the drawing buffers to a CSS box of w × h pixels. */
  resize(w: number, h: number): void {
    if (w <= 0 || h <= 0) return;
    this.width = w;
    this.height = h;
    this.renderer.setSize(w, h, false);
    this.labelRenderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  /**
   * Dynamic resolution: feed the wall time between two animated frames [ms]. Every 12 frames,
   * if the average frame took longer than 1/35 s the drawing buffer's pixel ratio drops by 20 %
   * (not below 0.5); if it took less than 1/55 s it rises by 10 % (not above the device's, at
   * most 2). Software WebGL (no GPU) then stays fluid at the cost of sharpness.
   */
  adapt(frameMs: number): void {
    if (!(frameMs > 0) || frameMs > 500) return;
    this.frameMsAvg = 0.75 * this.frameMsAvg + 0.25 * frameMs;
    if (++this.framesSinceAdapt < 12) return;
    this.framesSinceAdapt = 0;
    let next = this.pixelRatio;
    if (this.frameMsAvg > 1000 / 35) next = Math.max(this.minPixelRatio, this.pixelRatio * 0.8);
    else if (this.frameMsAvg < 1000 / 55) next = Math.min(this.maxPixelRatio, this.pixelRatio * 1.1);
    if (Math.abs(next - this.pixelRatio) > 1e-3) {
      this.pixelRatio = next;
      this.renderer.setPixelRatio(next);
      if (this.width > 0) this.renderer.setSize(this.width, this.height, false);
    }
  }

  /** Back to the full pixel ratio (when paused: still frames are cheap). */
  restoreResolution(): void {
    this.frameMsAvg = 16.7;
    this.framesSinceAdapt = 0;
    if (this.pixelRatio === this.maxPixelRatio) return;
    this.pixelRatio = this.maxPixelRatio;
    this.renderer.setPixelRatio(this.pixelRatio);
    if (this.width > 0) this.renderer.setSize(this.width, this.height, false);
  }

  /** Draw one frame (WebGL and labels); the caller's loop updates the controls. */
  render(): void {
    if (this.disposed) return;
    this.renderer.render(this.scene, this.camera);
    // triangles of the last frame, read by benchmarks/web_fps.mjs for the quality sheet (docs/quality.md)
    const triangles = String(this.renderer.info.render.triangles);
    const canvas = this.renderer.domElement;
    if (canvas.dataset.triangles !== triangles) canvas.dataset.triangles = triangles;
    this.labelRenderer.render(this.scene, this.camera);
    this.declutterLabels();
  }

  /** The replayed robot of the physics check drawn over the plan (null removes it). */
  ghost: GhostRobot | null = null;

  setGhost(series: GhostSeries | null, t = 0): void {
    this.ghost?.dispose();
    this.ghost = null;
    if (!series || this.disposed) return;
    this.ghost = new GhostRobot(series);
    this.ghost.setTime(t);
    this.scene.add(this.ghost.object);
  }

  /** Rename the instrument labels (language switch); their sizes are measured again. */
  setInstrumentNames(names: Record<string, string>): void {
    this.rig.setInstrumentNames(names);
    this.labelSizes = new WeakMap();
  }

  /**
   * Lift instrument labels that would cover one another (neighbouring cells seen edge-on) just
   * above each other; call after `labelRenderer.render`. Positions are projected as the CSS2D
   * renderer does (anchor at the bottom centre of the label); sizes are measured once per label.
   */
  declutterLabels(): void {
    if (this.disposed || this.width <= 0) return;
    const labels = this.rig.instrumentLabels.filter((l) => l.visible && l.element.style.display !== "none");
    if (labels.length < 2) return;
    const v = new Vector3();
    const boxes: ScreenBox[] = labels.map((l) => {
      const el = l.element;
      let size = this.labelSizes.get(el);
      if (!size || size[0] === 0) {
        size = [el.offsetWidth, el.offsetHeight];
        this.labelSizes.set(el, size);
      }
      v.setFromMatrixPosition(l.matrixWorld).project(this.camera);
      const x = (v.x * 0.5 + 0.5) * this.width;
      const y = (-v.y * 0.5 + 0.5) * this.height;
      return { x: x - size[0] * l.center.x, y: y - size[1] * l.center.y, w: size[0], h: size[1] };
    });
    const dy = declutterOffsets(boxes, 2);
    labels.forEach((l, i) => {
      const m = dy[i] ? `${Math.round(dy[i])}px` : "";
      if (l.element.style.marginTop !== m) l.element.style.marginTop = m;
    });
  }

  /** Free every GPU resource, the controls' listeners and the label elements. Idempotent. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.ghost?.dispose();
    this.controls.dispose();
    this.rig.dispose();
    this.scene.traverse((obj) => {
      const light = obj as unknown as { dispose?: () => void; isLight?: boolean };
      if (light.isLight && light.dispose) light.dispose();
    });
    this.scene.clear();
    this.renderer.renderLists.dispose();
    this.renderer.dispose();
    // Release the WebGL context now rather than at garbage collection (browsers cap live contexts).
    this.renderer.forceContextLoss();
    this.labelRenderer.domElement.remove();
    this.labelHost.replaceChildren();
  }
}
