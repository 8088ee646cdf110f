/**
 * The S³ scenes: the unit quaternions by stereographic projection (q, −q, their great circles, the
 * unit sphere of the half turns, the path from a to b with slerp's and nlerp's ticks), and beside it
 * the aeroplane turned by q and by −q. Every position comes from the S³ model (src/math); this file
 * only draws, on demand (the renderer host draws when asked or while "Play" runs).
 */
import * as THREE from 'three';
import { addVec3, createVec3, scaleVec3, vec3 } from '../math';
import type { Quat, Vec3 } from '../math';
import { createRendererHost, type RendererHost } from './renderer-host';
import { VIEW_RADIUS, movingPointsTo, type DrawnPoint, type S3Model } from './s3-model';
import {
  COLORS,
  addLights,
  attachOrbit,
  disposeTree,
  makeAirplane,
  makeAxes,
  makeCamera,
  makeLabel,
  makeTube,
  material,
  textColor,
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

export interface S3SceneOptions {
  readonly label: string;
  readonly lostMessage: string;
  readonly camera: Vec3 | null;
  readonly saveCamera: (cam: string) => void;
}

export interface S3Scene {
  readonly host: RendererHost;
  update(model: S3Model): void;
  /** Shows slerp's and nlerp's moving points at t ∈ [0, 1] (the "Play" animation); null hides them. */
  showMoving(t: number | null): void;
  dispose(): void;
}

const AXIS_LENGTH = 2.4;
const LABEL_HEIGHT = 0.22;

/**
 * The page's text colour for the labels (light on dark in the dark theme). A view builds its scenes
 * before it puts them into the page, and a detached element has no computed colour: then the body's.
 */
function inkOf(container: HTMLElement): string {
  return textColor(container.isConnected ? container : document.body);
}
const sphereGeometry = () => new THREE.SphereGeometry(1, 24, 16);

/** A point marker with a label; a point beyond the drawn region is a wire ring-like ball. */
function marker(point: DrawnPoint, color: number, name: string, ink: string, size = 0.09): THREE.Object3D[] {
  if (!point.at) return [];
  const mesh = new THREE.Mesh(
    sphereGeometry(),
    point.clamped ? new THREE.MeshBasicMaterial({ color, wireframe: true }) : material(color),
  );
  mesh.scale.setScalar(point.clamped ? size * 1.6 : size);
  toThreeVector3(point.at, mesh.position);
  const label = makeLabel(point.clamped ? `${name} ⋯` : name, ink, LABEL_HEIGHT);
  toThreeVector3(addVec3(point.at, vec3(0, 0, 0.2)), label.position);
  return [mesh, label];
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

/** Everything that depends on the model: q, −q, their circles, the path and its ticks. */
function buildDynamic(m: S3Model, ink: string): THREE.Group {
  const group = new THREE.Group();
  // The great circle through 1, q, −1, −q (the turns about n̂) projects to the line along n̂.
  group.add(
    makeTube([scaleVec3(m.axis, -VIEW_RADIUS), scaleVec3(m.axis, VIEW_RADIUS)], S3_COLORS.axisCircle, 0.018),
  );
  const nLabel = makeLabel('n', ink, LABEL_HEIGHT);
  toThreeVector3(scaleVec3(m.axis, AXIS_LENGTH * 1.05), nLabel.position);
  group.add(nLabel);
  const bodyColor = { x: COLORS.x, y: COLORS.y, z: COLORS.z };
  for (const circle of m.bodyCircles) {
    for (const run of circle.runs) group.add(makeTube(run, bodyColor[circle.axis], 0.01, 0.55));
  }
  group.add(
    ...marker(m.qPoint, S3_COLORS.q, 'q', ink, 0.1),
    ...marker(m.minusQPoint, S3_COLORS.minusQ, '−q', ink, 0.1),
  );

  const path = m.path;
  for (const run of path.runs) group.add(makeTube(run, S3_COLORS.path, 0.022, 0.8));
  const tick = (p: Vec3 | null, color: number, shape: THREE.BufferGeometry, size: number) => {
    if (!p) return;
    const mesh = new THREE.Mesh(shape, material(color));
    mesh.scale.setScalar(size);
    toThreeVector3(p, mesh.position);
    group.add(mesh);
  };
  const ball = sphereGeometry();
  const octahedron = new THREE.OctahedronGeometry(1);
  path.slerpTicks.forEach((p) => tick(p, S3_COLORS.slerp, ball, 0.055));
  path.nlerpTicks.forEach((p) => tick(p, S3_COLORS.nlerp, octahedron, 0.045));
  group.add(
    ...marker(path.aPoint, S3_COLORS.path, 'a', ink, 0.07),
    ...marker(path.bPoint, S3_COLORS.path, 'b', ink, 0.07),
  );
  if (path.flipped) group.add(...marker(path.minusBPoint, S3_COLORS.path, '−b', ink, 0.07));
  return group;
}

export function createS3Scene(container: HTMLElement, model: S3Model, options: S3SceneOptions): S3Scene {
  const scene = new THREE.Scene();
  addLights(scene);
  const ink = inkOf(container);
  const camera = makeCamera(options.camera ?? vec3(4.6, 3.4, 2.6));
  const host = createRendererHost(container, scene, camera, {
    label: options.label,
    lostMessage: options.lostMessage,
  });
  const orbit = attachOrbit(host, camera, options.saveCamera);
  scene.add(makeAxes(AXIS_LENGTH, ink, 0.018), unitSphere(), ...fixedLabels(ink));

  let dynamic = buildDynamic(model, ink);
  scene.add(dynamic);
  let current = model;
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
      scene.remove(dynamic);
      disposeTree(dynamic);
      dynamic = buildDynamic(m, ink);
      scene.add(dynamic);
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
      orbit.dispose();
      host.dispose();
      disposeTree(scene);
    },
  };
}

export interface DoubleCoverScene {
  readonly host: RendererHost;
  /** Turns the left aeroplane by q and the right one by −q. */
  update(q: Quat): void;
  dispose(): void;
}

/** Two aeroplanes side by side, one turned by q and one by −q: they always look the same. */
export function createDoubleCoverScene(
  container: HTMLElement,
  q: Quat,
  options: S3SceneOptions,
): DoubleCoverScene {
  const scene = new THREE.Scene();
  addLights(scene);
  const ink = inkOf(container);
  const camera = makeCamera(options.camera ?? vec3(9, 2.2, 3.8));
  const host = createRendererHost(container, scene, camera, {
    label: options.label,
    lostMessage: options.lostMessage,
  });
  const orbit = attachOrbit(host, camera, options.saveCamera);
  const planes = [-1.9, 1.9].map((y, i) => {
    const holder = new THREE.Group();
    holder.position.set(0, y, 0);
    const plane = makeAirplane(1.1);
    holder.add(plane, makeAxes(1.25, ink, 0.02));
    const label = makeLabel(i === 0 ? 'q' : '−q', ink, 0.5);
    label.position.set(0, 0, 1.6);
    holder.add(label);
    scene.add(holder);
    return plane;
  });
  const show = (turn: Quat) => {
    toThreeQuaternion(turn, planes[0]!.quaternion);
    // three.js is handed −q as it is: that it draws the same attitude is the double cover at work
    planes[1]!.quaternion.set(-turn.x, -turn.y, -turn.z, -turn.s);
    host.requestRender();
  };
  show(q);
  return {
    host,
    update: show,
    dispose() {
      orbit.dispose();
      host.dispose();
      disposeTree(scene);
    },
  };
}
