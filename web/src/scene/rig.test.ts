import {
  Box3,
  BufferAttribute,
  BufferGeometry,
  Material,
  Mesh,
  type MeshLambertMaterial,
  Object3D,
  Vector3,
} from "three";
import { describe, expect, it } from "vitest";

import example1 from "../__fixtures__/example1_falls.json";
import example2 from "../__fixtures__/example2.json";
import unreachable from "../__fixtures__/unreachable.json";
import { fromView, toView, VIEW_SCALE } from "./frame";
import { hipOffsetF, sectionShape } from "./layout";
import { INSTRUMENTS } from "../model/catalog";
import { COLORS, LEG_COLORS } from "../model/palette";
import { supportLegs } from "../model/polygon";
import { linkGeometry } from "./geometry";
import { domLabel } from "./labels";
import { RobotRig } from "./rig";
import { PHASE_LABELS, type PhaseLabel, type ResultDoc, type Vec3 } from "../model/result";

const doc2 = example2 as unknown as ResultDoc;
const doc1 = example1 as unknown as ResultDoc;
const docU = unreachable as unknown as ResultDoc;
const DEG = Math.PI / 180;

function dist(a: Vector3, b: Vector3): number {
  return a.distanceTo(b);
}

function byName(rig: RobotRig, name: string): Mesh {
  const obj = rig.root.getObjectByName(name);
  if (!obj) throw new Error(`no object ${name}`);
  return obj as Mesh;
}

/** World position of a mesh-local point. */
function world(obj: Object3D, local: Vector3): Vector3 {
  obj.updateWorldMatrix(true, false);
  return local.clone().applyMatrix4(obj.matrixWorld);
}

/** The series index of the first sample whose phase label is `label`. */
function firstIndexOf(doc: ResultDoc, label: PhaseLabel): number {
  return doc.timeseries.phase_label.indexOf(label);
}

describe("RobotRig on Example 2 (SPEC §7.2)", () => {
  const rig = new RobotRig(doc2, { label: domLabel });
  const ts = doc2.timeseries;
  const { L1_mm, L2_mm } = doc2.input.legs;

  it("supports the quadrilateral 1-2-4-3 and drops the swing leg (SPEC §3.4–3.5)", () => {
    expect(supportLegs(0)).toEqual([1, 2, 4, 3]);
    expect(supportLegs(2)).toEqual([1, 4, 3]); // BL swing
    expect(supportLegs(4)).toEqual([1, 2, 3]); // BR swing
    expect(supportLegs(1)).toEqual([2, 4, 3]); // FL swing
    expect(supportLegs(3)).toEqual([1, 2, 4]); // FR swing
  });

  it("links run from the engine hip to its knee and from the knee to its foot at every phase", () => {
    for (const label of PHASE_LABELS) {
      const i = firstIndexOf(doc2, label) + (label === "INIT" ? 0 : 3);
      rig.setPose(i);
      for (let leg = 1; leg <= 4; leg++) {
        const thigh = byName(rig, `thigh-${leg}`);
        const shank = byName(rig, `shank-${leg}`);
        const Q = toView(ts.hip_mm[i][leg - 1]);
        const K = toView(ts.knee_mm[i][leg - 1]);
        const P = toView(ts.foot_mm[i][leg - 1]);
        // The link geometry runs from local 0 to local +y·L: its far end must land on the engine's
        // next joint, which also checks |QK| = L1 and |KP| = L2 in the engine's positions.
        expect(dist(world(thigh, new Vector3()), Q)).toBeLessThan(1e-9);
        expect(dist(world(thigh, new Vector3(0, L1_mm * VIEW_SCALE, 0)), K)).toBeLessThan(2e-6);
        expect(dist(world(shank, new Vector3(0, L2_mm * VIEW_SCALE, 0)), P)).toBeLessThan(2e-6);
      }
    }
  });

  it("at t = 0 each knee is behind and below its hip and the shank points forward-down (SPEC §3.3)", () => {
    rig.setPose(0);
    for (let leg = 1; leg <= 4; leg++) {
      const Q = fromView(byName(rig, `hip-${leg}`).position);
      const K = fromView(byName(rig, `knee-${leg}`).position);
      const P = fromView(byName(rig, `foot-${leg}`).position);
      // In ΣF (rotate ΣB differences by Rot(Y, -φ)ᵀ = Rot(Y, φ)): x_F = cosφ x + sinφ z.
      const phi = ts.pitch_deg[0] * DEG;
      const toF = (v: Vec3) => [
        Math.cos(phi) * v[0] + Math.sin(phi) * v[2],
        v[1],
        -Math.sin(phi) * v[0] + Math.cos(phi) * v[2],
      ];
      const qk = toF([K[0] - Q[0], K[1] - Q[1], K[2] - Q[2]]);
      const kp = toF([P[0] - K[0], P[1] - K[1], P[2] - K[2]]);
      expect(qk[0]).toBeLessThan(0); // knee behind
      expect(qk[2]).toBeLessThan(0); // knee below
      expect(kp[0]).toBeGreaterThan(0); // shank forward
      expect(kp[2]).toBeLessThan(0); // shank down
      // α0 = 45°: the thigh makes 45° with -Z_F; β0 = -90°: the shank is at -45° from -Z_F.
      expect(Math.atan2(-qk[0], -qk[2]) / DEG).toBeCloseTo(45, 3);
      expect(Math.atan2(-kp[0], -kp[2]) / DEG).toBeCloseTo(-45, 3);
    }
  });

  it("puts the plate at O with pitch φ, so the ΣF hip offsets land on the engine hips", () => {
    for (const i of [0, 150, 400, 799]) {
      rig.setPose(i);
      rig.body.updateWorldMatrix(true, true);
      const { length_mm: l, width_mm: w } = doc2.input.frame;
      for (let leg = 1; leg <= 4; leg++) {
        const p = toView(hipOffsetF(leg, l, w)).applyMatrix4(rig.body.matrixWorld);
        expect(dist(p, toView(ts.hip_mm[i][leg - 1]))).toBeLessThan(2e-6);
      }
      expect(dist(rig.body.position, toView(ts.body_center_mm[i]))).toBeLessThan(1e-12);
    }
  });

  it("draws the plate l × w × 5 mm and the instruments on their cells (SPEC §3.6)", () => {
    rig.setPose(0);
    const plate = byName(rig, "frame-plate");
    plate.geometry.computeBoundingBox();
    const size = plate.geometry.boundingBox!.getSize(new Vector3());
    expect(size.x).toBeCloseTo(0.9, 6); // l along view x
    expect(size.y).toBeCloseTo(0.005, 6); // d along view y (plate normal)
    expect(size.z).toBeCloseTo(0.6, 6); // w along view z
    // Cell 2 (robotic arm) is row 1, column 2: ᶠp = (l/3, 0, 0); the block sits on the top face.
    const arm = byName(rig, "instrument-2-robotic_arm");
    arm.geometry.computeBoundingBox();
    const e = arm.geometry.boundingBox!.getSize(new Vector3()).y / VIEW_SCALE;
    const phi = ts.pitch_deg[0] * DEG;
    const O = ts.body_center_mm[0];
    const f = [300, 0, 2.5 + e / 2]; // ΣF [mm]
    // ᴮp = O + Rot(Y, -φ) ᶠp, Rot(Y, -φ) = [[cosφ, 0, -sinφ], [0, 1, 0], [sinφ, 0, cosφ]].
    const expected: Vec3 = [
      O[0] + Math.cos(phi) * f[0] - Math.sin(phi) * f[2],
      O[1] + f[1],
      O[2] + Math.sin(phi) * f[0] + Math.cos(phi) * f[2],
    ];
    expect(dist(world(arm, new Vector3()), toView(expected))).toBeLessThan(1e-9);
    expect(rig.root.getObjectByName("instrument-5-radio_antenna")).toBeTruthy();
    expect(rig.root.getObjectByName("instrument-8-solar_panel")).toBeTruthy();
    expect(rig.root.getObjectByName("instrument-1-camera")).toBeUndefined();
  });

  it("draws the support polygon of the phase on the slope under the support feet", () => {
    const theta = doc2.input.slope_deg * DEG;
    const n = new Vector3(-Math.sin(theta), 0, Math.cos(theta));
    for (const [label, legs] of [
      ["SU1", [1, 2, 4, 3]],
      ["BL", [1, 4, 3]],
      ["FR", [1, 2, 4]],
    ] as const) {
      const i = firstIndexOf(doc2, label) + 5;
      rig.setPose(i);
      const fill = byName(rig, "support-polygon");
      const g = fill.geometry as BufferGeometry;
      const pos = g.getAttribute("position") as BufferAttribute;
      const order = legs.length === 4 ? [0, 1, 2, 0, 2, 3] : [0, 1, 2];
      expect(g.drawRange.count).toBe(order.length);
      order.forEach((v, k) => {
        const p = fromView(new Vector3(pos.getX(k), pos.getY(k), pos.getZ(k)));
        const foot = ts.foot_mm[i][legs[v] - 1];
        expect(p[0]).toBeCloseTo(foot[0], 0);
        expect(p[1]).toBeCloseTo(foot[1], 3);
        // On the slope plane (n̂ · p = 0), lifted 1 mm along n̂.
        expect(n.x * p[0] + n.y * p[1] + n.z * p[2]).toBeCloseTo(1, 3);
      });
    }
  });

  it("puts the ZMP and CoM markers on the ground under their (x, y)", () => {
    const theta = doc2.input.slope_deg * DEG;
    for (const i of [0, 120, 333]) {
      rig.setPose(i);
      const z = fromView(byName(rig, "zmp").position);
      const c = fromView(byName(rig, "com-projection").position);
      const zmp = ts.zmp_mm![i]!;
      const com = ts.com_mm[i];
      // lifted along n̂ = (-sinθ, 0, cosθ) by a few mm: x shifts by lift·sinθ at most 2.5 mm
      expect(Math.abs(z[0] - zmp[0])).toBeLessThan(1);
      expect(z[1]).toBeCloseTo(zmp[1], 6);
      expect(Math.abs(c[0] - com[0])).toBeLessThan(1);
      expect(c[1]).toBeCloseTo(com[1], 6);
      expect(z[2]).toBeCloseTo(z[0] * Math.tan(theta) + 2.5 / Math.cos(theta), 3);
      expect(dist(byName(rig, "com").position, toView(com))).toBeLessThan(1e-12);
    }
  });

  it("draws the α and β arcs from their reference rays to the thigh and the shank", () => {
    const i = firstIndexOf(doc2, "BL") + 40;
    rig.setPose(i);
    const arcs = rig.root.children.filter((o) => o.type === "Line") as unknown as { geometry: BufferGeometry }[];
    // Arc endpoints: find, for leg 2 (swinging), the arc whose last point is 110 mm from Q along QK.
    const Q = toView(ts.hip_mm[i][1]);
    const K = toView(ts.knee_mm[i][1]);
    const P = toView(ts.foot_mm[i][1]);
    const alongQK = Q.clone().add(K.clone().sub(Q).setLength(0.11));
    const alongKP = K.clone().add(P.clone().sub(K).setLength(0.08));
    const ends = arcs.map((a) => {
      const pos = a.geometry.getAttribute("position") as BufferAttribute;
      const k = pos.count - 1;
      return new Vector3(pos.getX(k), pos.getY(k), pos.getZ(k));
    });
    expect(Math.min(...ends.map((e) => dist(e, alongQK)))).toBeLessThan(1e-5);
    expect(Math.min(...ends.map((e) => dist(e, alongKP)))).toBeLessThan(1e-5);
  });

  it("grows the foot trails with the pose and mutates, never re-creates, objects", () => {
    const before: string[] = [];
    rig.root.traverse((o) => before.push(o.uuid));
    for (let i = 0; i < ts.t_s.length; i += 37) rig.setPose(i);
    rig.setPose(250);
    const after: string[] = [];
    rig.root.traverse((o) => after.push(o.uuid));
    expect(after).toEqual(before);
    const trail = rig.root.children.find(
      (o) => o.type === "Line" && (o as Mesh).geometry.getAttribute("position").count === ts.t_s.length,
    ) as Mesh;
    expect(trail.geometry.drawRange.count).toBe(251);
  });

  it("finds the sample index of a time and clamps out-of-range indices", () => {
    expect(rig.indexAtTime(-5)).toBe(0);
    expect(rig.indexAtTime(0.05)).toBe(0);
    expect(rig.indexAtTime(0.1)).toBe(1);
    expect(rig.indexAtTime(12.34)).toBe(123);
    expect(rig.indexAtTime(1e9)).toBe(ts.t_s.length - 1);
    rig.setPose(1e9);
    expect(rig.index).toBe(ts.t_s.length - 1);
    rig.setPose(Number.NaN);
    expect(rig.index).toBe(0);
  });

  it("labels O, Q_i, K_i, P_i of the four legs, ΣB/ΣF/ΣH_i axes and α_i, β_i", () => {
    const html: string[] = [];
    rig.root.traverse((o) => {
      const el = (o as unknown as { element?: HTMLElement }).element;
      if (el) html.push(el.innerHTML);
    });
    for (let leg = 1; leg <= 4; leg++) {
      for (const p of ["Q", "K", "P", "α", "β"]) expect(html).toContain(`${p}<sub>${leg}</sub>`);
      expect(html).toContain(`X<sub>H${leg}</sub>`);
    }
    expect(html).toContain("O");
    for (const f of ["B", "F"]) for (const a of ["X", "Y", "Z"]) expect(html).toContain(`${a}<sub>${f}</sub>`);
  });

  it("hides and shows annotation groups", () => {
    rig.setAnnotations({ points: false, angles: false });
    const q1 = rig.root.getObjectByName("hip-1")!.children[0];
    expect(q1.visible).toBe(false);
    rig.setAnnotations({ points: true });
    expect(q1.visible).toBe(true);
    expect(rig.getAnnotations().angles).toBe(false);
  });
});

describe("RobotRig on a fall and an unreachable plan", () => {
  it("shows the first-exit marker at the ZMP of the exit from that instant on (SPEC §4.21)", () => {
    const rig = new RobotRig(doc1);
    const fe = doc1.summary.first_exit!;
    const marker = byName(rig, "first-exit");
    rig.setPose(rig.count - 2);
    expect(marker.visible).toBe(false);
    rig.setPose(rig.count - 1);
    expect(doc1.timeseries.sample_index[rig.count - 1]).toBe(fe.sample_index);
    expect(marker.visible).toBe(true);
    const p = fromView(marker.position);
    expect(Math.abs(p[0] - fe.zmp_mm![0])).toBeLessThan(1);
    expect(p[1]).toBeCloseTo(fe.zmp_mm![1], 6);
    rig.dispose();
  });

  it("highlights the unreachable leg at the last sample only", () => {
    const rig = new RobotRig(docU);
    const leg = docU.summary.unreachable!.leg;
    const mat = byName(rig, `thigh-${leg}`).material as unknown as { emissive: { getHexString(): string } };
    rig.setPose(0);
    expect(mat.emissive.getHexString()).toBe("000000");
    rig.setPose(rig.count - 1);
    expect(mat.emissive.getHexString()).not.toBe("000000");
    // No ZMP in an unreachable series (SPEC §6.3): the marker stays hidden.
    expect(byName(rig, "zmp").visible).toBe(false);
    rig.dispose();
  });

  it("refuses a document without samples with a clear message", () => {
    const empty = { ...doc2, timeseries: { ...doc2.timeseries, t_s: [] } } as ResultDoc;
    expect(() => new RobotRig(empty)).toThrow(/at least one sample/);
  });
});

describe("link geometry of each section, to scale", () => {
  const size = (g: BufferGeometry) => {
    g.computeBoundingBox();
    return g.boundingBox as Box3;
  };
  it("runs from 0 to L along +y with the section across", () => {
    const cases = [
      [{ type: "rect_solid", a_mm: 30, b_mm: 40 }, 40, 30],
      [{ type: "rect_hollow", a1_mm: 30, b1_mm: 40, a2_mm: 24, b2_mm: 34 }, 40, 30],
      [{ type: "circ_solid", D_mm: 50 }, 50, 50],
      [{ type: "circ_hollow", D1_mm: 40, D2_mm: 32 }, 40, 40],
    ] as const;
    for (const [section, sx, sz] of cases) {
      const b = size(linkGeometry(sectionShape(section as never), 380));
      expect(b.min.y).toBeCloseTo(0, 6);
      expect(b.max.y).toBeCloseTo(0.38, 6);
      expect(b.max.x - b.min.x).toBeCloseTo(sx * 1e-3, 4);
      expect(b.max.z - b.min.z).toBeCloseTo(sz * 1e-3, 4);
    }
  });
});

describe("dispose", () => {
  it("frees every geometry and material and removes the label elements", () => {
    const host = document.createElement("div");
    document.body.appendChild(host);
    const rig = new RobotRig(doc2, { label: domLabel });
    const geometries = new Set<BufferGeometry>();
    const materials = new Set<Material>();
    const elements: HTMLElement[] = [];
    rig.root.traverse((o) => {
      const m = o as Mesh;
      if (m.geometry) geometries.add(m.geometry);
      if (m.material) materials.add(m.material as Material);
      const el = (o as unknown as { element?: HTMLElement }).element;
      if (el) {
        host.appendChild(el); // as the CSS2D renderer would
        elements.push(el);
      }
    });
    expect(geometries.size).toBeGreaterThan(30);
    expect(elements.length).toBeGreaterThan(30);
    const freed = new Set<unknown>();
    geometries.forEach((g) => g.addEventListener("dispose", () => freed.add(g)));
    materials.forEach((m) => m.addEventListener("dispose", () => freed.add(m)));
    rig.dispose();
    expect(freed.size).toBe(geometries.size + materials.size);
    expect(host.children.length).toBe(0);
    expect(rig.root.children.length).toBe(0);
  });
});

describe("instrument labels", () => {
  it("are renamed in place when the language changes, keeping their cell numbers", () => {
    const rig = new RobotRig(doc2, {
      label: domLabel,
      instrumentNames: { robotic_arm: "机械臂", radio_antenna: "无线电天线", solar_panel: "太阳能电池板" },
    });
    const cells = Object.keys((doc2.input as unknown as { layout: Record<string, string> }).layout)
      .map(Number)
      .sort();
    expect(rig.instrumentLabels.map((l) => (l.userData as { cell: number }).cell).sort()).toEqual(cells);
    expect(rig.instrumentLabels.some((l) => l.element.textContent?.includes("机械臂"))).toBe(true);
    rig.setInstrumentNames({ robotic_arm: "robotic arm", radio_antenna: "radio antenna", solar_panel: "solar panel" });
    const texts = rig.instrumentLabels.map((l) => l.element.textContent ?? "");
    expect(texts.join(" ")).not.toMatch(/[\u4e00-\u9fff]/);
    for (const l of rig.instrumentLabels)
      expect(l.element.textContent).toContain(`#${(l.userData as { cell: number }).cell}`);
    expect(texts.some((x) => x.startsWith("robotic arm"))).toBe(true);
    rig.dispose();
  });
});

describe("materials", () => {
  it("colour each part from the shared palette: legs by leg, instruments by the catalogue", () => {
    const rig = new RobotRig(doc2);
    const hex = (m: Mesh) => `#${(m.material as MeshLambertMaterial).color.getHexString()}`;
    for (let leg = 1; leg <= 4; leg++) {
      expect(hex(byName(rig, `thigh-${leg}`))).toBe(LEG_COLORS[leg - 1]);
      expect(byName(rig, `shank-${leg}`).material).toBe(byName(rig, `thigh-${leg}`).material);
    }
    const layout = (doc2.input as unknown as { layout: Record<string, string> }).layout;
    for (const [cell, key] of Object.entries(layout)) {
      expect(hex(byName(rig, `instrument-${cell}-${key}`))).toBe(INSTRUMENTS[key as keyof typeof INSTRUMENTS].color);
    }
    expect(hex(byName(rig, "frame-plate"))).toBe(COLORS.plate);
    rig.dispose();
  });
});
