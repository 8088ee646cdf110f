/**
 * The interpolation scene (paper §5.1): four aeroplanes side by side, one per method, each inside a
 * faint sphere on which the tip of its nose traces its path. Orientations and paths come from the
 * interpolation model (src/math); three.js only draws them.
 */
import * as THREE from 'three';
import { addVec3, createQuat, rotateVector, vec3 } from '../math';
import type { Quat, Vec3 } from '../math';
import { attachPoseDrag, type PoseDragCallbacks } from './interpolation-drag';
import {
  INTERPOLATION_METHODS,
  orientationAtTo,
  tipPath,
  type InterpolationMethod,
  type Keyframes,
} from './interpolation-model';
import type { RendererHost } from './renderer-host';
import {
  type StageOptions,
  createStage,
  disposeTree,
  makeAirplane,
  makeLabel,
  makeTube,
  material,
  showTubePrefix,
  textColor,
} from './scene-kit';
import { toThreeQuaternion, toThreeVector3 } from './three-adapter';

/** Colour of each method, shared with the view's legend. */
export const METHOD_COLORS: Readonly<Record<InterpolationMethod, number>> = {
  euler: 0xd62828,
  nlerp: 0xe07a00,
  slerp: 0x1d4ed8,
  squad: 0x2a9d40,
};

/** The nose tip in the aeroplane's frame: its path is drawn on a sphere of this radius. */
export const NOSE = vec3(1.3, 0, 0);
const SPACING = 3.6;
/**
 * Points on each path (a multiple of TICKS). Under software WebGL a frame costs about half a
 * microsecond per triangle, whatever the resolution (measured with SwiftShader: 55 000 triangles,
 * 26 ms of GPU-process CPU per frame; 29 ms at half the pixels, 38 at all): so the paths, dots and
 * spheres have as many triangles as a projector at 1920×1080 shows, and no more (a dot a few pixels
 * across looks as round with 8 × 5 faces as with 10 × 8).
 */
const SAMPLES = 120;
/** Dots on the full path at equal steps of t, so uneven speed shows as uneven spacing. */
const TICKS = 24;
/** The shortest time between two rebuilds of the paths while the keys keep changing (a drag). */
const PATH_REBUILD_MS = 100;

export interface InterpolationSceneOptions extends StageOptions {
  readonly names: Readonly<Record<InterpolationMethod, string>>;
  /** Posing a keyframe by dragging an aeroplane reports here (none: no posing). */
  readonly pose?: PoseDragCallbacks;
}

export interface InterpolationScene {
  readonly host: RendererHost;
  setKeys(frames: Keyframes): void;
  show(t: number): void;
  /**
   * Starts posing a keyframe of orientation `q` (the aeroplanes become arcballs; the view shows that
   * keyframe's t), follows it after a change, or ends posing (null).
   */
  pose(q: Quat | null): void;
  dispose(): void;
}

interface Lane {
  readonly method: InterpolationMethod;
  readonly centre: Vec3;
  readonly plane: THREE.Group;
  readonly sphere: THREE.Mesh;
  traced: THREE.Mesh;
  path: Vec3[];
  statics: THREE.Group;
}

/**
 * Notes the orientation each aeroplane shows on the container as `data-orientations`, JSON
 * `{"euler":[w,x,y,z],…}` (rounded to 6 decimals), a moment after it changed and at most ten times a
 * second while it plays: tests compare poses as quaternions, not as pixels.
 */
function orientationsPublisher(container: HTMLElement, lanes: readonly Lane[]) {
  let timer: ReturnType<typeof setTimeout> | null = null;
  const now = () => {
    timer = null;
    const r = (v: number) => Math.round(v * 1e6) / 1e6;
    const shown = Object.fromEntries(
      lanes.map(({ method, plane: { quaternion: q } }) => [method, [r(q.w), r(q.x), r(q.y), r(q.z)]]),
    );
    container.dataset.orientations = JSON.stringify(shown);
  };
  const publish = () => void (timer ??= setTimeout(now, 100));
  publish.dispose = () => {
    if (timer) clearTimeout(timer);
  };
  return publish;
}

/** Asks for `run` soon: at most once every `ms` milliseconds however often asked, always after the last ask. */
function throttle(run: () => void, ms: number) {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let last = -Infinity;
  const ask = () => {
    timer ??= setTimeout(
      () => {
        timer = null;
        last = performance.now();
        run();
      },
      Math.max(0, last + ms - performance.now()),
    );
  };
  ask.cancel = () => {
    if (timer) clearTimeout(timer);
  };
  return ask;
}

export function createInterpolationScene(
  container: HTMLElement,
  frames: Keyframes,
  options: InterpolationSceneOptions,
): InterpolationScene {
  const ink = textColor(container);
  const stage = createStage(container, options, {
    position: vec3(0, -15, 4),
    target: vec3(0, 0, -0.2),
    fov: 38,
  });
  const { scene, host } = stage;
  const sphereGeometry = new THREE.SphereGeometry(1, 24, 16);
  const dot = new THREE.SphereGeometry(0.045, 8, 5);
  const key = new THREE.SphereGeometry(0.09, 10, 7);

  let current = frames;
  const lanes: Lane[] = INTERPOLATION_METHODS.map((method, i) => {
    // a 2 × 2 grid, so the four fit a screen-shaped box
    const centre = vec3(((i % 2) - 0.5) * SPACING, 0, (0.5 - Math.floor(i / 2)) * SPACING);
    const sphere = new THREE.Mesh(
      sphereGeometry,
      material(0x9aa8b8, { transparent: true, opacity: 0.12, depthWrite: false }),
    );
    sphere.scale.setScalar(NOSE.x);
    toThreeVector3(centre, sphere.position);
    const plane = makeAirplane(NOSE.x * 0.92, 0xe8e4dc, METHOD_COLORS[method]);
    toThreeVector3(centre, plane.position);
    const label = makeLabel(options.names[method], ink, 0.36);
    toThreeVector3(addVec3(centre, vec3(0, 0, -1.6)), label.position);
    scene.add(sphere, plane, label);
    return { method, centre, plane, sphere, traced: new THREE.Mesh(), path: [], statics: new THREE.Group() };
  });

  const buildPaths = () => {
    for (const lane of lanes) {
      scene.remove(lane.statics);
      disposeTree(lane.statics);
      lane.statics = new THREE.Group();
      lane.path = tipPath(current, lane.method, NOSE, SAMPLES).map((p) => addVec3(p, lane.centre));
      lane.statics.add(makeTube(lane.path, METHOD_COLORS[lane.method], 0.014, 0.45, 4));
      // The part travelled so far: the same path, thicker, shown up to t by its draw range.
      lane.traced = makeTube(lane.path, METHOD_COLORS[lane.method], 0.035, 1, 6);
      lane.statics.add(lane.traced);
      // Tick dots and key markers as two instanced meshes (two draw calls instead of dozens).
      const ticks = new THREE.InstancedMesh(dot, material(METHOD_COLORS[lane.method]), TICKS + 1);
      const place = new THREE.Matrix4();
      for (let k = 0; k <= TICKS; k++) {
        const p = lane.path[Math.round((k / TICKS) * SAMPLES)]!;
        ticks.setMatrixAt(k, place.makeTranslation(p.x, p.y, p.z));
      }
      const keys = new THREE.InstancedMesh(key, material(0x111827), current.quats.length);
      current.quats.forEach((q, k) => {
        const p = addVec3(rotateVector(q, NOSE), lane.centre);
        keys.setMatrixAt(k, place.makeTranslation(p.x, p.y, p.z));
      });
      lane.statics.add(ticks, keys);
      scene.add(lane.statics);
    }
  };

  let shownT = 0;
  const orientation = createQuat(); // reused every frame
  const publish = orientationsPublisher(container, lanes);
  const show = (t: number) => {
    shownT = t;
    for (const lane of lanes) {
      toThreeQuaternion(orientationAtTo(orientation, current, lane.method, t), lane.plane.quaternion);
      showTubePrefix(lane.traced, t);
    }
    publish();
    host.requestRender();
  };
  const posing = options.pose
    ? attachPoseDrag(
        host,
        lanes.map((lane) => ({ ...lane, color: METHOD_COLORS[lane.method] })),
        NOSE.x,
        options.pose,
      )
    : null;

  // The paths (8 tubes) take milliseconds to build, a drag changes the keys on every move: the
  // aeroplanes follow at once, the paths at most every PATH_REBUILD_MS and after the last change.
  const rebuildPaths = throttle(() => {
    buildPaths();
    show(shownT);
  }, PATH_REBUILD_MS);

  buildPaths();
  show(0);
  return {
    host,
    setKeys(next) {
      current = next;
      show(shownT);
      rebuildPaths();
    },
    show,
    pose(q) {
      posing?.pose(q);
      // the spheres are the balls to grab: a little more visible while they can be
      for (const lane of lanes) (lane.sphere.material as THREE.MeshStandardMaterial).opacity = q ? 0.2 : 0.12;
      host.requestRender();
    },
    dispose() {
      rebuildPaths.cancel();
      posing?.dispose();
      publish.dispose();
      stage.dispose();
      sphereGeometry.dispose();
      dot.dispose();
      key.dispose();
    },
  };
}
