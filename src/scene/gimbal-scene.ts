/**
 * The gimbal scene (paper §4) and its quaternion twin. The rings' world orientations and the axes
 * the sliders turn about come from the gimbal model (src/math); three.js only draws them.
 * Ring planes: each ring contains its own pivot axis and the pivots of the ring inside it — the
 * outer ring (about x) holds the middle ring's y pivots, so it lies in the xy plane; the middle
 * ring (about y) holds the inner ring's z pivots: the yz plane; the inner ring (about z) the xz plane.
 */
import * as THREE from 'three';
import { vec3 } from '../math';
import type { Quat, Vec3 } from '../math';
import type { GimbalModel } from './gimbal-model';
import { attachGimbalDrag, type GimbalDragCallbacks } from './gimbal-drag';
import type { RendererHost } from './renderer-host';
import {
  COLORS,
  type StageOptions,
  aimArrow,
  createStage,
  makeAirplane,
  makeArrow,
  makeAxes,
  makeLabel,
  material,
  textColor,
} from './scene-kit';
import { toThreeQuaternion, toThreeVector3 } from './three-adapter';

export interface GimbalSceneOptions extends StageOptions {
  /** The gimbal scene only: dragging a ring reports its new angle here (none: no dragging). */
  readonly drag?: GimbalDragCallbacks;
}

export interface GimbalScene {
  readonly host: RendererHost;
  update(model: GimbalModel): void;
  dispose(): void;
}

const RADII = { outer: 2.5, middle: 2.05, inner: 1.6 } as const;

function ring(
  radius: number,
  color: number,
  planeTurn: (m: THREE.Mesh) => void,
  pivot: Vec3,
  pivotReach: number,
) {
  const group = new THREE.Group();
  const torus = new THREE.Mesh(
    new THREE.TorusGeometry(radius, 0.07, 16, 96),
    material(color, { roughness: 0.35 }),
  );
  planeTurn(torus);
  group.add(torus);
  // The two pins this ring turns on, reaching out to its parent (or the fixed frame).
  for (const sign of [1, -1]) {
    const from = vec3(pivot.x * radius * sign, pivot.y * radius * sign, pivot.z * radius * sign);
    const to = vec3(pivot.x * pivotReach * sign, pivot.y * pivotReach * sign, pivot.z * pivotReach * sign);
    const pin = makeArrow(from, to, 0x9aa3ad, 0.05);
    pin.children.pop();
    group.add(pin);
  }
  return group;
}

/**
 * The three axes the angles turn about, each an arrow through the centre with its label; in the
 * lock the two that coincide are drawn thick and highlighted. The arrows keep their length, so
 * `show` turns them in place (each axis has its plain and its highlighted arrow, one shown).
 */
function gimbalAxes(parent: THREE.Object3D, ink: string) {
  const axes = (
    [
      ['γ', COLORS.x, 3.5, true],
      ['β', COLORS.y, 3.2, false],
      ['α', COLORS.z, 2.9, true],
    ] as const
  ).map(([name, color, reach, locks]) => {
    const arrow = (hot: boolean) => {
      const made = makeArrow(
        vec3(0, -reach, 0),
        vec3(0, reach, 0),
        hot ? COLORS.highlight : color,
        hot ? 0.05 : 0.025,
      );
      parent.add(made);
      return made;
    };
    const label = makeLabel(name, ink, 0.45);
    parent.add(label);
    return { name, reach, locks, plain: arrow(false), hot: locks ? arrow(true) : null, label };
  });
  return (m: GimbalModel) => {
    const aligned = m.state !== 'free';
    [m.axisGamma, m.axisBeta, m.axisAlpha].forEach((axis, k) => {
      const { name, reach, plain, hot, label } = axes[k]!;
      const tip = vec3(axis.x * reach, axis.y * reach, axis.z * reach);
      const shown = hot && aligned ? hot : plain;
      plain.visible = shown === plain;
      if (hot) hot.visible = shown === hot;
      aimArrow(shown, vec3(-tip.x, -tip.y, -tip.z), tip);
      toThreeVector3(vec3(tip.x * 1.1, tip.y * 1.1, tip.z * 1.1 + (name === 'α' ? 0.35 : 0)), label.position);
    });
  };
}

export function createGimbalScene(
  container: HTMLElement,
  model: GimbalModel,
  options: GimbalSceneOptions,
): GimbalScene {
  const ink = textColor(container);
  const stage = createStage(container, options, { position: vec3(10, -8.5, 5.5) });
  const { scene, camera, host } = stage;

  const outer = ring(RADII.outer, COLORS.x, () => {}, vec3(1, 0, 0), RADII.outer + 0.45);
  const middle = ring(
    RADII.middle,
    COLORS.y,
    (m) => (m.rotation.y = Math.PI / 2),
    vec3(0, 1, 0),
    RADII.outer,
  );
  const inner = ring(RADII.inner, COLORS.z, (m) => (m.rotation.x = Math.PI / 2), vec3(0, 0, 1), RADII.middle);
  const plane = makeAirplane(1.2);
  inner.add(plane);
  // The fixed frame: two posts holding the outer ring's x pivots.
  const frameMat = material(0x6b7280);
  for (const sign of [1, -1]) {
    const post = new THREE.Mesh(new THREE.BoxGeometry(0.18, 0.18, 2.8), frameMat);
    post.position.set(sign * (RADII.outer + 0.5), 0, -1.3);
    scene.add(post);
  }
  scene.add(outer, middle, inner);
  let current = model;
  const torusOf = (ring: THREE.Group) => ring.children[0] as THREE.Mesh;
  const drag = options.drag
    ? attachGimbalDrag(
        host,
        camera,
        [
          { angle: 'gamma', torus: torusOf(outer) },
          { angle: 'beta', torus: torusOf(middle) },
          { angle: 'alpha', torus: torusOf(inner) },
        ],
        () => current,
        options.drag,
      )
    : null;

  const showAxes = gimbalAxes(scene, ink);
  const apply = (m: GimbalModel) => {
    current = m;
    toThreeQuaternion(m.outer, outer.quaternion);
    toThreeQuaternion(m.middle, middle.quaternion);
    toThreeQuaternion(m.inner, inner.quaternion);
    showAxes(m);
    host.requestRender();
  };
  apply(model);
  return {
    host,
    update: apply,
    dispose() {
      drag?.dispose();
      stage.dispose();
    },
  };
}

export interface QuaternionScene {
  readonly host: RendererHost;
  update(q: Quat): void;
  dispose(): void;
}

/** The same aeroplane turned by a quaternion, with the world axes x, y, z. */
export function createQuaternionScene(
  container: HTMLElement,
  q: Quat,
  options: GimbalSceneOptions,
): QuaternionScene {
  const stage = createStage(container, options, { position: vec3(7, -6, 4.2) });
  const { scene, host } = stage;
  scene.add(makeAxes(2.3, textColor(container), 0.03));
  const plane = makeAirplane(1.2);
  scene.add(plane);
  const apply = (next: Quat) => {
    toThreeQuaternion(next, plane.quaternion);
    host.requestRender();
  };
  apply(q);
  return {
    host,
    update: apply,
    dispose: stage.dispose,
  };
}
