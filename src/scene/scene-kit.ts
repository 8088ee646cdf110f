/**
 * Building blocks shared by the scene views: colours, lights, solid arrows, tubes, text labels,
 * labelled axes, a z-up orbit camera whose position lives in the URL, and freeing GPU memory.
 * Geometry (directions, positions) always comes from src/math; this file only turns it into meshes.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import {
  cross,
  degToRad,
  dotVec3,
  fromAxisAngle,
  fromUnitVectors,
  lengthVec3,
  normalizeVec3,
  rotateVector,
  vec3,
} from '../math';
import type { Vec3 } from '../math';
import { toThreeQuaternion, toThreeVector3 } from './three-adapter';
import { hostOf } from './host-registry';
import { createRendererHost, type RendererHost } from './renderer-host';
import { formatVec3 } from './view-params';

/** Red, green, blue for x, y, z, as in every 3D tool; calm accents for the rest. */
export const COLORS = {
  x: 0xd62828,
  y: 0x2a9d40,
  z: 0x1d4ed8,
  axis: 0xe07a00,
  point: 0x4b5563,
  image: 0x7c3aed,
  arc: 0xe07a00,
  highlight: 0xf5b700,
} as const;

const UP = vec3(0, 1, 0);

/** Hemisphere light plus a sun: soft, readable shading in light and dark themes. */
export function addLights(scene: THREE.Scene): void {
  scene.add(new THREE.HemisphereLight(0xffffff, 0x556677, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(4, -3, 8);
  scene.add(sun);
}

export function material(
  color: number,
  options: THREE.MeshStandardMaterialParameters = {},
): THREE.MeshStandardMaterial {
  return new THREE.MeshStandardMaterial({ color, roughness: 0.5, metalness: 0.05, ...options });
}

/** A solid arrow from `from` to `to` (cylinder shaft and cone head), with radius `radius`. */
export function makeArrow(from: Vec3, to: Vec3, color: number, radius = 0.04): THREE.Group {
  const group = new THREE.Group();
  const d = vec3(to.x - from.x, to.y - from.y, to.z - from.z);
  const length = lengthVec3(d);
  if (length === 0) return group;
  const head = Math.min(length * 0.35, radius * 7);
  const mat = material(color);
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length - head, 12), mat);
  shaft.position.y = (length - head) / 2;
  const cone = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.6, head, 16), mat);
  cone.position.y = length - head / 2;
  group.add(shaft, cone);
  return aimArrow(group, from, to);
}

/**
 * Points an arrow built along +y from its foot (as {@link makeArrow} and {@link makeDashedArrow}
 * build them) from `from` towards `to`, in place: a scene whose arrows keep their length turns
 * them instead of building new ones.
 */
export function aimArrow<T extends THREE.Object3D>(arrow: T, from: Vec3, to: Vec3): T {
  const d = vec3(to.x - from.x, to.y - from.y, to.z - from.z);
  if (lengthVec3(d) === 0) return arrow;
  // Cylinders and cones stand along +y; turn +y onto the arrow's direction.
  toThreeQuaternion(fromUnitVectors(UP, normalizeVec3(d)), arrow.quaternion);
  toThreeVector3(from, arrow.position);
  return arrow;
}

/**
 * A tube through `points` (for arcs and paths: WebGL lines are one pixel thin on most systems).
 * `sides`: faces around it; a tube a few pixels thick looks as round with fewer, and under software
 * WebGL each triangle costs (see renderer-host.ts).
 */
export function makeTube(
  points: readonly Vec3[],
  color: number,
  radius = 0.03,
  opacity = 1,
  sides = 8,
): THREE.Mesh {
  const mat = material(color, opacity < 1 ? { transparent: true, opacity, depthWrite: false } : {});
  return new THREE.Mesh(tubeGeometry(points, radius, sides), mat);
}

function tubeGeometry(points: readonly Vec3[], radius: number, sides: number): THREE.TubeGeometry {
  const curve = new THREE.CatmullRomCurve3(points.map((p) => toThreeVector3(p)));
  // a straight piece needs one segment; a curve through few points more, to be smooth
  const segments = points.length === 2 ? 1 : Math.max(8, points.length - 1);
  return new THREE.TubeGeometry(curve, segments, radius, sides, false);
}

/**
 * Moves a tube built by {@link makeTube} onto new `points`, keeping its radius, sides and
 * material: only the geometry is made again (a new material would cost a shader compile when the
 * old one was the last of its kind), and the same points give the same tube as a new one.
 */
export function setTubePoints(tube: THREE.Mesh, points: readonly Vec3[]): void {
  const { radius, radialSegments } = (tube.geometry as THREE.TubeGeometry).parameters;
  tube.geometry.dispose();
  tube.geometry = tubeGeometry(points, radius, radialSegments);
}

/** How the tubes of a {@link tubeSet} look (as {@link makeTube}'s arguments). */
export interface TubeLook {
  readonly radius: number;
  readonly opacity?: number;
  readonly sides?: number;
  /** A solid at each run's last point (a tick's head), `size` across, in the tubes' material. */
  readonly end?: { readonly shape: THREE.BufferGeometry; readonly size: number };
}

/**
 * Tubes of one look along a changing number of runs (a curve cut where it leaves the picture, or
 * the strokes of ruler ticks): `show` reuses the tubes it has, hides the ones not needed and makes
 * more only when there are more runs than ever before. All share one material.
 */
export function tubeSet(parent: THREE.Object3D, color: number, look: TubeLook) {
  const tubes: THREE.Mesh[] = [];
  let shared: THREE.Material | null = null;
  const makeOne = (run: readonly Vec3[]) => {
    const tube = makeTube(run, color, look.radius, look.opacity, look.sides);
    if (shared) {
      (tube.material as THREE.Material).dispose();
      tube.material = shared;
    } else shared = tube.material as THREE.Material;
    if (look.end) {
      // a child of the tube (whose geometry is in its parent's coordinates), moved by `show`
      const end = new THREE.Mesh(look.end.shape, shared);
      end.scale.setScalar(look.end.size);
      tube.add(end);
    }
    tubes.push(tube);
    parent.add(tube);
  };
  return {
    show(runs: readonly (readonly Vec3[])[]) {
      runs.forEach((run, k) => {
        if (k < tubes.length) setTubePoints(tubes[k]!, run);
        else makeOne(run);
        const end = tubes[k]!.children[0];
        if (end) toThreeVector3(run[run.length - 1]!, end.position);
      });
      tubes.forEach((tube, k) => (tube.visible = k < runs.length));
    },
  };
}

/**
 * A dot with its name above it (`lift` higher), moved in place by `show`: a dot `far` (beyond the
 * drawn region) is a wire ball 1.6 times the size with "⋯" after its name, one at null is hidden.
 */
export function labelledDot(
  parent: THREE.Object3D,
  o: {
    readonly shape: THREE.BufferGeometry;
    readonly color: number;
    readonly size: number;
    readonly name: string;
    readonly ink: string;
    readonly labelHeight: number;
    readonly lift: number;
  },
) {
  const solid = material(o.color);
  let wire: THREE.Material | null = null;
  const mesh = new THREE.Mesh<THREE.BufferGeometry, THREE.Material>(o.shape, solid);
  const label = makeLabel(o.name, o.ink, o.labelHeight);
  parent.add(mesh, label);
  return {
    show(at: Vec3 | null, far = false) {
      mesh.visible = label.visible = at !== null;
      if (!at) return;
      mesh.material = far
        ? (wire ??= new THREE.MeshBasicMaterial({ color: o.color, wireframe: true }))
        : solid;
      mesh.scale.setScalar(far ? o.size * 1.6 : o.size);
      toThreeVector3(at, mesh.position);
      label.setText(far ? `${o.name} ⋯` : o.name);
      label.position.set(at.x, at.y, at.z + o.lift);
    },
    dispose() {
      // the material not in use is not under the scene, where disposeTree frees the rest
      (mesh.material === solid ? wire : solid)?.dispose();
    },
  };
}

/**
 * A dashed arrow from `from` to `to`: short cylinders with gaps and a cone head. For a line that runs
 * along another (the rotation axis along a coordinate axis): thinner than that one and with gaps, so
 * the solid arrow under it stays visible.
 */
export function makeDashedArrow(
  from: Vec3,
  to: Vec3,
  color: number,
  { radius = 0.02, dash = 0.32, gap = 0.22 } = {},
): THREE.Group {
  const group = new THREE.Group();
  const d = vec3(to.x - from.x, to.y - from.y, to.z - from.z);
  const length = lengthVec3(d);
  if (length === 0) return group;
  const head = Math.min(length * 0.35, radius * 12);
  const mat = material(color);
  const piece = new THREE.CylinderGeometry(radius, radius, 1, 8);
  for (let start = 0; start < length - head; start += dash + gap) {
    const size = Math.min(dash, length - head - start);
    const shaft = new THREE.Mesh(piece, mat);
    shaft.scale.y = size;
    shaft.position.y = start + size / 2;
    group.add(shaft);
  }
  const cone = new THREE.Mesh(new THREE.ConeGeometry(radius * 3.5, head, 16), mat);
  cone.position.y = length - head / 2;
  group.add(cone);
  return aimArrow(group, from, to);
}

/**
 * Shows only the first `fraction` ∈ [0, 1] of a tube built by {@link makeTube}, by its draw range:
 * TubeGeometry stores its segments in order along the curve, 6 indices per radial face each, so no
 * geometry is rebuilt while an animation runs.
 */
export function showTubePrefix(tube: THREE.Mesh, fraction: number): void {
  const geometry = tube.geometry as THREE.TubeGeometry;
  const { tubularSegments, radialSegments } = geometry.parameters;
  const segments = Math.round(Math.min(1, Math.max(0, fraction)) * tubularSegments);
  geometry.setDrawRange(0, segments * radialSegments * 6);
}

/**
 * A text label as a sprite (always faces the camera, drawn over the scene): `height` is its height
 * in world units. Drawn on a 2D canvas at 4× resolution so it stays sharp.
 *
 * Labels are written in the page's ink, `color` at first (see {@link textColor}). They keep
 * following it: before a label is drawn after the theme changed (the system's light/dark setting or
 * the app's `data-theme`), it reads the text colour of the canvas it is drawn on and repaints itself
 * if that differs. So every scene's labels recolour live, also those a scene rebuilds later from the
 * colour it noted at its start.
 */
export function makeLabel(text: string, color: string, height = 0.5): Label {
  const font = 64;
  const sprite = new THREE.Sprite() as Label;
  sprite.setText = () => {};
  const ctx = document.createElement('canvas').getContext('2d');
  if (!ctx) return sprite;
  const canvas = ctx.canvas;
  const material = new THREE.SpriteMaterial({ depthTest: false, transparent: true });
  sprite.material = material;
  sprite.renderOrder = 10;
  let shown = text;
  let ink = color;
  const paint = () => {
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.font = `600 ${font}px system-ui, sans-serif`;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'center';
    ctx.fillStyle = ink;
    ctx.fillText(shown, canvas.width / 2, canvas.height / 2 + 2);
    if (material.map) material.map.needsUpdate = true;
  };
  /** Sizes the canvas to the text; a new size needs a new texture (a texture's size is fixed). */
  const layout = () => {
    ctx.font = `600 ${font}px system-ui, sans-serif`;
    const width = Math.ceil(ctx.measureText(shown).width) + 24;
    const resized = width !== canvas.width || !material.map;
    if (resized) {
      material.map?.dispose();
      canvas.width = width;
      canvas.height = font + 24;
    }
    paint();
    if (resized) {
      const texture = new THREE.CanvasTexture(canvas);
      texture.colorSpace = THREE.SRGBColorSpace;
      material.map = texture;
      material.needsUpdate = true;
    }
    sprite.scale.set((height * width) / canvas.height, height, 1);
  };
  layout();
  sprite.setText = (next) => {
    if (next === shown) return;
    shown = next;
    layout();
  };
  followInk(sprite, color, (now) => {
    ink = now;
    paint();
  });
  return sprite;
}

/** A text label that can change its text: it repaints only when the text is a new one. */
export interface Label extends THREE.Sprite {
  setText(text: string): void;
}

/** Bumped whenever the theme may have changed; a label compares it with the one it last checked. */
let inkGeneration = 0;
let watchingTheme = false;

/**
 * Lets `sprite` repaint itself in its canvas' text colour once per theme change. three calls a
 * sprite's onBeforeRender just before it draws it (after frustum culling, before its texture is
 * bound), with the renderer whose canvas is in the page: its computed colour is the container's.
 */
function followInk(sprite: THREE.Sprite, drawn: string, repaint: (ink: string) => void): void {
  watchTheme();
  let checked = -1; // the first draw checks too: a scene may have been built off the page
  let ink = drawn;
  sprite.onBeforeRender = (renderer) => {
    if (checked === inkGeneration) return;
    checked = inkGeneration;
    const canvas = renderer.domElement;
    const now = canvas.isConnected ? getComputedStyle(canvas).color : '';
    if (!now) return;
    if (canvas.parentElement) canvas.parentElement.dataset.labelInk = now;
    if (now === ink) return;
    ink = now;
    repaint(now);
  };
}

/**
 * Watches, once per page, what changes the page's text colour: the system's colour scheme
 * (`prefers-color-scheme`, which the styles follow through `light-dark()`) and the `data-theme`
 * (`?theme=`) and classes of the root element. On a change every scene on the page draws once more,
 * and its labels repaint (see {@link followInk}).
 */
function watchTheme(): void {
  if (watchingTheme || typeof window === 'undefined' || !window.matchMedia) return;
  watchingTheme = true;
  const changed = () => {
    inkGeneration++;
    for (const canvas of document.querySelectorAll('canvas')) {
      const container = canvas.parentElement;
      if (container) hostOf(container)?.requestRender();
    }
  };
  window.matchMedia('(prefers-color-scheme: dark)').addEventListener('change', changed);
  new MutationObserver(changed).observe(document.documentElement, {
    attributes: true,
    attributeFilter: ['data-theme', 'class', 'style'],
  });
}

/**
 * Text colour of the page (light or dark theme), for labels drawn into the scene. Views build their
 * scene before its box is in the document, where a detached element has no computed style: then the
 * page's own text colour (the body's, which follows `?theme=`) is the one the box will get. The colour
 * is noted on the element as `data-label-ink`, so tests and tools can check its contrast; once the
 * labels are drawn, the container of their canvas notes the colour they were drawn in.
 */
export function textColor(element: HTMLElement): string {
  const styled = element.isConnected ? element : document.body;
  const color = (styled && getComputedStyle(styled).color) || '#1d232b';
  element.dataset.labelInk = color;
  return color;
}

/**
 * Right-handed coordinate axes x, y, z (red, green, blue) of length `length`, labelled at their
 * tips (`labelHeight` high, in world units), with thin lines for the negative half axes (the paper's
 * figure 3).
 */
export function makeAxes(
  length: number,
  labelColor: string,
  radius = 0.035,
  labelHeight = length * 0.08,
): THREE.Group {
  const group = new THREE.Group();
  const axes: [string, Vec3, number][] = [
    ['x', vec3(1, 0, 0), COLORS.x],
    ['y', vec3(0, 1, 0), COLORS.y],
    ['z', vec3(0, 0, 1), COLORS.z],
  ];
  for (const [name, dir, color] of axes) {
    const tip = vec3(dir.x * length, dir.y * length, dir.z * length);
    group.add(makeArrow(vec3(0, 0, 0), tip, color, radius));
    const negative = makeArrow(
      vec3(0, 0, 0),
      vec3(-tip.x * 0.6, -tip.y * 0.6, -tip.z * 0.6),
      color,
      radius * 0.4,
    );
    negative.children.pop(); // no head on the negative half
    group.add(negative);
    const label = makeLabel(name, labelColor, labelHeight);
    toThreeVector3(vec3(tip.x * 1.08, tip.y * 1.08, tip.z * 1.08), label.position);
    group.add(label);
  }
  return group;
}

/** Frees the geometries, materials and textures of everything under `root`. */
export function disposeTree(root: THREE.Object3D): void {
  root.traverse((node) => {
    const mesh = node as THREE.Mesh;
    mesh.geometry?.dispose();
    const materials = Array.isArray(mesh.material) ? mesh.material : mesh.material ? [mesh.material] : [];
    for (const m of materials) {
      (m as THREE.SpriteMaterial).map?.dispose();
      m.dispose();
    }
  });
}

/** A z-up perspective camera (the paper's axes: z up, right-handed) at `position`, looking at `target`. */
export function makeCamera(position: Vec3, target: Vec3 = vec3(0, 0, 0), fov = 40): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(fov, 1, 0.1, 500);
  camera.up.set(0, 0, 1);
  toThreeVector3(position, camera.position);
  camera.lookAt(toThreeVector3(target));
  return camera;
}

/** Degrees per arrow key press. */
const KEY_STEP_DEG = 5;

/**
 * Orbit with mouse and touch (three's OrbitControls) and with the keyboard while the canvas has
 * focus: ←/→ turn about the vertical z axis, ↑/↓ tilt, +/− zoom. (OrbitControls' own keys pan, so
 * they are not used.) The camera position is written to the URL parameter `cam` when a move ends.
 */
export function attachOrbit(
  host: RendererHost,
  camera: THREE.PerspectiveCamera,
  saveCamera: (cam: string) => void,
  target: Vec3 = vec3(0, 0, 0),
): { dispose(): void } {
  const controls = new OrbitControls(camera, host.canvas);
  toThreeVector3(target, controls.target);
  controls.enablePan = false;
  controls.update();
  const save = () => saveCamera(formatVec3(vec3(camera.position.x, camera.position.y, camera.position.z), 2));
  controls.addEventListener('change', host.requestRender);
  controls.addEventListener('end', save);

  const onKey = (event: KeyboardEvent) => {
    const offset = vec3(
      camera.position.x - target.x,
      camera.position.y - target.y,
      camera.position.z - target.z,
    );
    let next: Vec3;
    const step = degToRad(KEY_STEP_DEG);
    if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') {
      next = rotateVector(fromAxisAngle(vec3(0, 0, 1), event.key === 'ArrowLeft' ? -step : step), offset);
    } else if (event.key === 'ArrowUp' || event.key === 'ArrowDown') {
      // tilt about the horizontal axis at right angles to the view; stop short of the poles
      const side = cross(vec3(0, 0, 1), offset);
      if (lengthVec3(side) === 0) return;
      const turned = rotateVector(fromAxisAngle(side, event.key === 'ArrowUp' ? -step : step), offset);
      const elevation = Math.asin(dotVec3(normalizeVec3(turned), vec3(0, 0, 1)));
      if (Math.abs(elevation) < degToRad(85)) next = turned;
      else return;
    } else if (event.key === '+' || event.key === '=' || event.key === '-') {
      const k = event.key === '-' ? 1.1 : 1 / 1.1;
      next = vec3(offset.x * k, offset.y * k, offset.z * k);
    } else {
      return;
    }
    event.preventDefault();
    camera.position.set(target.x + next.x, target.y + next.y, target.z + next.z);
    controls.update();
    host.requestRender();
    save();
  };
  host.canvas.addEventListener('keydown', onKey);
  return {
    dispose() {
      host.canvas.removeEventListener('keydown', onKey);
      controls.removeEventListener('change', host.requestRender);
      controls.removeEventListener('end', save);
      controls.dispose();
    },
  };
}

/** What every scene view is given: its canvas' name, the lost-context note, the camera from the URL. */
export interface StageOptions {
  readonly label: string;
  readonly lostMessage: string;
  /** Camera position from the URL, or null for the view's default. */
  readonly camera: Vec3 | null;
  /** Writes the camera position (`cam`) to the URL when an orbit ends. */
  readonly saveCamera: (cam: string) => void;
}

/** A view's own camera: where it stands by default, what it looks at (and orbits about), its field of view. */
export interface StageView {
  readonly position: Vec3;
  readonly target?: Vec3;
  readonly fov?: number;
  /** Called after a size change, before the frame is drawn (see `HostOptions`). */
  readonly onResize?: (width: number, height: number, camera: THREE.PerspectiveCamera) => void;
}

/**
 * A scene view's stage: a lit scene, its z-up camera with the orbit controls, and the renderer host
 * that draws them into `container`. `dispose` frees all of it, and whatever was added to the scene.
 */
export function createStage(container: HTMLElement, options: StageOptions, view: StageView) {
  const scene = new THREE.Scene();
  addLights(scene);
  const camera = makeCamera(options.camera ?? view.position, view.target, view.fov);
  const onResize = view.onResize;
  const host = createRendererHost(container, scene, camera, {
    label: options.label,
    lostMessage: options.lostMessage,
    onResize: onResize && ((width, height) => onResize(width, height, camera)),
  });
  const orbit = attachOrbit(host, camera, options.saveCamera, view.target);
  return {
    scene,
    camera,
    host,
    dispose: () => {
      orbit.dispose();
      host.dispose();
      disposeTree(scene);
    },
  };
}

/**
 * A small aeroplane, nose along +x (at distance `nose` from the centre), wings along y, fin up +z:
 * its orientation is easy to read from any side.
 */
export function makeAirplane(nose = 1.2, bodyColor = 0xe8e4dc, accent: number = COLORS.axis): THREE.Group {
  const plane = new THREE.Group();
  const body = material(bodyColor);
  const dark = material(0x3d4a5c);
  const tip = material(accent);
  const k = nose / 1.2;
  const fuselage = new THREE.Mesh(new THREE.CylinderGeometry(0.16 * k, 0.12 * k, 1.7 * k, 16), body);
  fuselage.rotation.z = -Math.PI / 2; // along x
  fuselage.position.x = -0.15 * k;
  const cone = new THREE.Mesh(new THREE.ConeGeometry(0.16 * k, 0.5 * k, 16), tip);
  cone.rotation.z = -Math.PI / 2;
  cone.position.x = 0.95 * k;
  const wings = new THREE.Mesh(new THREE.BoxGeometry(0.45 * k, 2.2 * k, 0.05 * k), dark);
  wings.position.x = 0.05 * k;
  const tail = new THREE.Mesh(new THREE.BoxGeometry(0.3 * k, 0.8 * k, 0.04 * k), dark);
  tail.position.x = -0.85 * k;
  const fin = new THREE.Mesh(new THREE.BoxGeometry(0.32 * k, 0.04 * k, 0.45 * k), tip);
  fin.position.set(-0.85 * k, 0, 0.24 * k);
  plane.add(fuselage, cone, wings, tail, fin);
  return plane;
}

/**
 * Defers `apply` to just before `scene` is next rendered (by the frame loop, after a resize or for
 * a PNG export alike) and keeps only the last value given meanwhile: several inputs in one frame
 * cost one rebuild, and an input's own paint does not wait for it (the host skips the frame after
 * an input, see frame-budget.ts). `flush` applies a waiting value at once (before an animation
 * step that builds on what is shown).
 */
export function beforeNextRender<T>(scene: THREE.Scene, apply: (value: T) => void) {
  let pending: { readonly value: T } | null = null;
  const flush = () => {
    if (!pending) return false;
    const { value } = pending;
    pending = null;
    apply(value);
    return true;
  };
  const previous = scene.onBeforeRender.bind(scene);
  scene.onBeforeRender = (...args) => {
    previous(...args);
    // the renderer brought the world matrices up to date before it called this
    if (flush()) scene.updateMatrixWorld();
  };
  return {
    set(value: T) {
      pending = { value };
    },
    flush,
  };
}
