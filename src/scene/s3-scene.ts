/**
 * The S³ scenes: the unit quaternions by stereographic projection (q, −q, their great circles, the
 * unit sphere of the half turns, the path from a to b with slerp's and nlerp's ticks), and beside it
 * the aeroplane turned by q and by −q. Every position comes from the S³ model (src/math); this file
 * only draws, on demand (the renderer host draws when asked or while "Play" runs).
 */
import * as THREE from 'three';
import { addVec3, createVec3, scaleVec3, vec3 } from '../math';
import type { Quat, Vec3 } from '../math';
import type { RendererHost } from './renderer-host';
import { VIEW_RADIUS, movingPointsTo, type DrawnPoint, type S3Model, type S3Path } from './s3-model';
import {
  COLORS,
  type StageOptions,
  beforeNextRender,
  createStage,
  labelledDot,
  makeAirplane,
  makeAxes,
  makeLabel,
  makeTube,
  material,
  setTubePoints,
  textColor,
  tubeSet,
} from './scene-kit';
import { METHOD_COLORS } from './interpolation-scene';
import { toThreeQuaternion, toThreeVector3 } from './three-adapter';

/** Colours of the S³ scene, shared with the view's legend. */
export const S3_COLORS = {
  q: COLORS.highlight,
  minusQ: 0xc026d3,
  axisCircle: 0x0d9488,
  sphere: 0x60a5fa,
  path: 0x64748b,
  slerp: METHOD_COLORS.slerp,
  nlerp: METHOD_COLORS.nlerp,
} as const;

export type S3SceneOptions = StageOptions;

export interface S3Scene {
  readonly host: RendererHost;
  update(model: S3Model): void;
  /** Shows slerp's and nlerp's moving points at t ∈ [0, 1] (the "Play" animation); null hides them. */
  showMoving(t: number | null): void;
  dispose(): void;
}

const AXIS_LENGTH = 2.4;
const LABEL_HEIGHT = 0.22;
/** How far a tick stands off the path. */
const TICK_LENGTH = 0.1;

/**
 * The page's text colour for the labels (light on dark in the dark theme). A view builds its scenes
 * before it puts them into the page, and a detached element has no computed colour: then the body's.
 */
function inkOf(container: HTMLElement): string {
  return textColor(container.isConnected ? container : document.body);
}
/**
 * Markers, ticks and the moving points are a few pixels to a few dozen across: 16 × 11 faces look
 * round there. Thin curves (a pixel or two) get four sides. Under software WebGL every triangle
 * costs (about half a microsecond, see src/scene/interpolation-scene.ts), and the S³ picture had
 * 60 000 of them, most in the three body circles.
 */
const sphereGeometry = () => new THREE.SphereGeometry(1, 16, 11);
const THIN_SIDES = 4;
const BODY_CIRCLE = { radius: 0.01, opacity: 0.55, sides: THIN_SIDES } as const;

/** A point with its label, drawn at a point of the model: clamped ones as a wire ball, "name ⋯". */
function marker(parent: THREE.Object3D, color: number, name: string, ink: string, size: number) {
  const dot = labelledDot(parent, {
    shape: sphereGeometry(),
    color,
    size,
    name,
    ink,
    labelHeight: LABEL_HEIGHT,
    lift: 0.2,
  });
  return {
    show: (point: DrawnPoint | null) => dot.show(point?.at ?? null, point?.clamped),
    dispose: () => dot.dispose(),
  };
}

/** The unit sphere (translucent) with its three great circles in the coordinate planes. */
function unitSphere(): THREE.Group {
  const group = new THREE.Group();
  const shell = new THREE.Mesh(
    new THREE.SphereGeometry(1, 48, 32),
    material(S3_COLORS.sphere, { transparent: true, opacity: 0.12, depthWrite: false }),
  );
  group.add(shell);
  const ring = (f: (c: number, s: number) => Vec3) =>
    makeTube(
      Array.from({ length: 97 }, (_, i) => f(Math.cos((i / 48) * Math.PI), Math.sin((i / 48) * Math.PI))),
      S3_COLORS.sphere,
      0.006,
      0.5,
      THIN_SIDES,
    );
  group.add(
    ring((c, s) => vec3(c, s, 0)),
    ring((c, s) => vec3(c, 0, s)),
    ring((c, s) => vec3(0, c, s)),
  );
  return group;
}

/** Labels of the fixed points: 1 at the origin, i, j, k on the unit sphere. */
function fixedLabels(ink: string): THREE.Object3D[] {
  const at = (text: string, p: Vec3) => {
    const label = makeLabel(text, ink, LABEL_HEIGHT * 0.9);
    toThreeVector3(p, label.position);
    return label;
  };
  const dot = (p: Vec3) => {
    const mesh = new THREE.Mesh(sphereGeometry(), material(S3_COLORS.sphere));
    mesh.scale.setScalar(0.04);
    toThreeVector3(p, mesh.position);
    return mesh;
  };
  const units: [string, Vec3][] = [
    ['i', vec3(1, 0, 0)],
    ['j', vec3(0, 1, 0)],
    ['k', vec3(0, 0, 1)],
  ];
  return [
    at('1', vec3(0.12, 0.12, -0.18)),
    ...units.flatMap(([name, p]) => [dot(p), at(name, addVec3(p, vec3(0.1, 0.1, 0.15)))]),
  ];
}

/** Ruler ticks along the path: a short stroke across it, `sign` sets the side, and a small solid at its end. */
function tickSet(parent: THREE.Object3D, color: number, shape: THREE.BufferGeometry, sign: number) {
  const strokes = tubeSet(parent, color, { radius: 0.006, sides: THIN_SIDES, end: { shape, size: 0.03 } });
  return {
    show(points: readonly (Vec3 | null)[], sides: readonly (Vec3 | null)[]) {
      strokes.show(
        points.flatMap((p, k) => {
          const side = sides[k];
          return p && side ? [[p, addVec3(p, scaleVec3(side, sign * TICK_LENGTH))]] : [];
        }),
      );
    },
  };
}

/** The path from a to b with slerp's ticks on its outer side and nlerp's on the inner side. */
function pathPart(parent: THREE.Object3D, ink: string) {
  const runs = tubeSet(parent, S3_COLORS.path, { radius: 0.012, opacity: 0.8, sides: THIN_SIDES });
  const slerpTicks = tickSet(parent, S3_COLORS.slerp, sphereGeometry(), 1);
  const nlerpTicks = tickSet(parent, S3_COLORS.nlerp, new THREE.OctahedronGeometry(1), -1);
  const ends = (['a', 'b', '−b'] as const).map((name) => marker(parent, S3_COLORS.path, name, ink, 0.07));
  return {
    show(path: S3Path) {
      runs.show(path.runs);
      slerpTicks.show(path.slerpTicks, path.slerpSides);
      nlerpTicks.show(path.nlerpTicks, path.nlerpSides);
      ends[0]!.show(path.aPoint);
      ends[1]!.show(path.bPoint);
      ends[2]!.show(path.flipped ? path.minusBPoint : null);
    },
    dispose: () => ends.forEach((end) => end.dispose()),
  };
}

/**
 * Everything that depends on the model: q, −q, their circles, the path and its ticks. Built once
 * and moved by `show` (a new rotation changes positions, not what is there); the path is drawn
 * again only when a or b changed.
 */
function dynamicPart(parent: THREE.Object3D, ink: string) {
  // The great circle through 1, q, −1, −q (the turns about n̂) projects to the line along n̂.
  const axisLine = makeTube([vec3(-1, 0, 0), vec3(1, 0, 0)], S3_COLORS.axisCircle, 0.018);
  const nLabel = makeLabel('n', ink, LABEL_HEIGHT);
  parent.add(axisLine, nLabel);
  const bodyCircles = {
    x: tubeSet(parent, COLORS.x, BODY_CIRCLE),
    y: tubeSet(parent, COLORS.y, BODY_CIRCLE),
    z: tubeSet(parent, COLORS.z, BODY_CIRCLE),
  };
  const q = marker(parent, S3_COLORS.q, 'q', ink, 0.1);
  const minusQ = marker(parent, S3_COLORS.minusQ, '−q', ink, 0.1);
  const path = pathPart(parent, ink);
  let shownPath: S3Path | null = null;
  return {
    show(m: S3Model) {
      setTubePoints(axisLine, [scaleVec3(m.axis, -VIEW_RADIUS), scaleVec3(m.axis, VIEW_RADIUS)]);
      toThreeVector3(scaleVec3(m.axis, AXIS_LENGTH * 1.05), nLabel.position);
      for (const circle of m.bodyCircles) bodyCircles[circle.axis].show(circle.runs);
      q.show(m.qPoint);
      minusQ.show(m.minusQPoint);
      // the model keeps its path while a and b stay (see s3Model)
      if (m.path !== shownPath) path.show(m.path);
      shownPath = m.path;
    },
    dispose() {
      q.dispose();
      minusQ.dispose();
      path.dispose();
    },
  };
}

export function createS3Scene(container: HTMLElement, model: S3Model, options: S3SceneOptions): S3Scene {
  const ink = inkOf(container);
  const stage = createStage(container, options, { position: vec3(4.4, -3.6, 2) });
  const { scene, host } = stage;
  scene.add(makeAxes(AXIS_LENGTH, ink, 0.018), unitSphere(), ...fixedLabels(ink));

  const dynamic = dynamicPart(scene, ink);
  dynamic.show(model);
  let current = model;
  // A new model is drawn just before the next frame: several inputs in one frame cost one update,
  // and the page paints an input's answer before the scene is rebuilt for it.
  const showModel = beforeNextRender(scene, (m: S3Model) => dynamic.show(m));
  // The moving points of "Play", positioned every frame from reused vectors (no allocation).
  const movingSlerp = new THREE.Mesh(sphereGeometry(), material(S3_COLORS.slerp, { emissive: 0x102a66 }));
  const movingNlerp = new THREE.Mesh(
    new THREE.OctahedronGeometry(1),
    material(S3_COLORS.nlerp, { emissive: 0x552a00 }),
  );
  movingSlerp.scale.setScalar(0.1);
  movingNlerp.scale.setScalar(0.09);
  movingSlerp.visible = movingNlerp.visible = false;
  scene.add(movingSlerp, movingNlerp);
  const slerpAt = createVec3();
  const nlerpAt = createVec3();

  return {
    host,
    update(m) {
      current = m;
      showModel.set(m);
      host.requestRender();
    },
    showMoving(t) {
      if (t === null) {
        movingSlerp.visible = movingNlerp.visible = false;
      } else {
        const shown = movingPointsTo(slerpAt, nlerpAt, current.path.a, current.path.b, t);
        movingSlerp.visible = shown.slerp;
        movingNlerp.visible = shown.nlerp;
        toThreeVector3(slerpAt, movingSlerp.position);
        toThreeVector3(nlerpAt, movingNlerp.position);
      }
      host.requestRender();
    },
    dispose() {
      dynamic.dispose();
      stage.dispose();
    },
  };
}

export interface DoubleCoverScene {
  readonly host: RendererHost;
  /** Turns the left aeroplane by q and the right one by −q. */
  update(q: Quat): void;
  dispose(): void;
}

/** Half the extent (world units) of one aeroplane with its label, across and along the pair. */
const PLANE_HALF = 1.45;
const PLANE_GAP = 1.9;

/**
 * Two aeroplanes, one turned by q and one by −q: they always look the same. Side by side in a wide
 * picture, one above the other in a tall one; the field of view is widened until both fit.
 */
export function createDoubleCoverScene(
  container: HTMLElement,
  q: Quat,
  options: S3SceneOptions,
): DoubleCoverScene {
  const ink = inkOf(container);
  const holders = ['q', '−q'].map((name) => {
    const holder = new THREE.Group();
    const plane = makeAirplane(1.1);
    holder.add(plane, makeAxes(1.25, ink, 0.02));
    const label = makeLabel(name, ink, 0.45);
    label.position.set(0, 0, 1.45);
    holder.add(label);
    return { holder, plane };
  });
  const layout = (width: number, height: number, camera: THREE.PerspectiveCamera) => {
    const aspect = width / height;
    const wide = aspect >= 1;
    holders.forEach(({ holder }, i) => {
      const offset = (i === 0 ? -1 : 1) * PLANE_GAP;
      if (wide) holder.position.set(0, offset, 0);
      else holder.position.set(0, 0, -offset * 0.9);
    });
    // extents of the pair: across (screen x) and up (screen y), plus a margin
    const across = wide ? PLANE_GAP + PLANE_HALF : PLANE_HALF;
    const up = wide ? PLANE_HALF + 0.35 : PLANE_GAP * 0.9 + PLANE_HALF + 0.35;
    const distance = camera.position.length();
    const halfHeight = Math.max(up, across / aspect) * 1.1;
    camera.fov = THREE.MathUtils.radToDeg(2 * Math.atan(halfHeight / distance));
    camera.updateProjectionMatrix();
  };
  const stage = createStage(container, options, { position: vec3(9, 2.2, 3.8), onResize: layout });
  const { host } = stage;
  stage.scene.add(...holders.map(({ holder }) => holder));
  const show = (turn: Quat) => {
    toThreeQuaternion(turn, holders[0]!.plane.quaternion);
    // three.js is handed −q as it is: that it draws the same attitude is the double cover at work
    holders[1]!.plane.quaternion.set(-turn.x, -turn.y, -turn.z, -turn.s);
    host.requestRender();
  };
  show(q);
  return {
    host,
    update: show,
    dispose: stage.dispose,
  };
}
