/**
 * The rotation scene (paper §3.2–3.3, figure 3): right-handed axes x, y, z, the rotation axis n̂,
 * the point p, its image q·p·q*, the arc between them with the angle, and a moving point for
 * "Play". Every position comes from the rotation model (src/math); this file only draws.
 */
import * as THREE from 'three';
import {
  addVec3,
  createQuat,
  createVec3,
  lengthVec3,
  normalizeVec3,
  rotateVector,
  rotateVectorFastTo,
  scaleVec3,
  subVec3,
  vec3,
} from '../math';
import type { Vec3 } from '../math';
import { arcPoints, turnAt, turnAtTo, type RotationModel } from './rotation-model';
import { createRendererHost, type RendererHost } from './renderer-host';
import { attachRotationDrag, type RotationDragCallbacks } from './rotation-drag';
import {
  COLORS,
  addLights,
  attachOrbit,
  disposeTree,
  makeAxes,
  makeCamera,
  makeDashedArrow,
  makeLabel,
  makeTube,
  material,
  showTubePrefix,
  textColor,
} from './scene-kit';
import { toThreeVector3 } from './three-adapter';

export interface RotationSceneOptions {
  readonly label: string;
  readonly lostMessage: string;
  /** Camera position from the URL, or null for the default view. */
  readonly camera: Vec3 | null;
  readonly saveCamera: (cam: string) => void;
  /** Formats the angle label, e.g. "60°". */
  readonly formatAngle: (degrees: number) => string;
  /** Direct manipulation: dragging the arcball, p or the axis' tip reports here (none: no dragging). */
  readonly drag?: RotationDragCallbacks;
}

export interface RotationScene {
  readonly host: RendererHost;
  /** Shows a new rotation (full turn drawn). */
  update(model: RotationModel): void;
  /** Shows the turn up to fraction t ∈ [0, 1] (the moving point and the arc so far). */
  showTurn(t: number): void;
  dispose(): void;
}

const AXIS_LENGTH = 7;

/** How far the axis line reaches: past the coordinate arrows (so their tips stay in sight) and past p. */
function axisReach(m: RotationModel): number {
  return Math.max(AXIS_LENGTH * 1.15, lengthVec3(m.point) * 1.15);
}

export function createRotationScene(
  container: HTMLElement,
  model: RotationModel,
  options: RotationSceneOptions,
): RotationScene {
  const scene = new THREE.Scene();
  addLights(scene);
  const ink = textColor(container);
  const camera = makeCamera(options.camera ?? vec3(17, 12.5, 10), vec3(0, 0, 2.5));
  const host = createRendererHost(container, scene, camera, {
    label: options.label,
    lostMessage: options.lostMessage,
  });
  const orbit = attachOrbit(host, camera, options.saveCamera, vec3(0, 0, 2.5));

  scene.add(makeAxes(AXIS_LENGTH, ink));
  // Things that change with the model live in this group and are rebuilt on update.
  let dynamic = new THREE.Group();
  scene.add(dynamic);
  const sphere = new THREE.SphereGeometry(1, 24, 16);
  const moving = new THREE.Mesh(sphere, material(COLORS.highlight, { emissive: 0x553c00 }));
  moving.scale.setScalar(0.17);
  moving.visible = false;
  scene.add(moving);
  // The arc travelled so far while playing: the whole arc, shown up to t by its draw range.
  let traced = new THREE.Mesh();
  let current = model;
  const drag = options.drag
    ? attachRotationDrag(host, camera, options.drag, {
        model: () => current,
        reach: () => axisReach(current),
      })
    : null;

  const point = (p: Vec3, color: number, name: string) => {
    const mesh = new THREE.Mesh(sphere, material(color));
    mesh.scale.setScalar(0.15);
    toThreeVector3(p, mesh.position);
    const label = makeLabel(name, ink, 0.55);
    toThreeVector3(addVec3(p, vec3(0, 0, 0.45)), label.position);
    return [mesh, label];
  };

  const build = (m: RotationModel) => {
    scene.remove(dynamic);
    disposeTree(dynamic);
    dynamic = new THREE.Group();
    const reach = axisReach(m);
    // The rotation axis through the origin, the arrow along +n̂ (the thumb of the right hand): dashed,
    // thinner than the coordinate axes and longer, so a coordinate arrow along it stays in sight.
    dynamic.add(makeDashedArrow(scaleVec3(m.axis, -reach), scaleVec3(m.axis, reach), COLORS.axis));
    const nLabel = makeLabel('n', ink, 0.55);
    toThreeVector3(scaleVec3(m.axis, reach * 1.07), nLabel.position);
    dynamic.add(nLabel);
    dynamic.add(...point(m.point, COLORS.point, 'p'), ...point(m.image, COLORS.image, 'p′'));
    // Faint lines from the origin: the vectors p and p′ (equal length, §3.3).
    dynamic.add(makeTube([vec3(0, 0, 0), m.point], COLORS.point, 0.018, 0.45));
    dynamic.add(makeTube([vec3(0, 0, 0), m.image], COLORS.image, 0.018, 0.45));
    if (m.radius > 1e-9) {
      // The whole circle p runs on (faint) and the arc of this turn (strong).
      const circle = arcPoints({ ...m, angle: 2 * Math.PI }, 96);
      dynamic.add(makeTube(circle, COLORS.arc, 0.012, 0.35));
      dynamic.add(makeTube(arcPoints(m, 64), COLORS.arc, 0.04));
      traced = makeTube(arcPoints(m, 64), COLORS.highlight, 0.06);
      traced.visible = false;
      dynamic.add(traced);
      // Radii from the circle's centre on the axis to p and p′, and the angle at the arc's middle.
      dynamic.add(makeTube([m.centre, m.point], COLORS.arc, 0.015, 0.6));
      dynamic.add(makeTube([m.centre, m.image], COLORS.arc, 0.015, 0.6));
      const middle = rotateVector(turnAt(m, 0.5), m.point);
      const outward = normalizeVec3(subVec3(middle, m.centre));
      const angleLabel = makeLabel(options.formatAngle((m.angle * 180) / Math.PI), ink, 0.5);
      toThreeVector3(addVec3(middle, scaleVec3(outward, 0.7)), angleLabel.position);
      dynamic.add(angleLabel);
    }
    scene.add(dynamic);
  };

  build(model);
  drag?.update(model);
  const movingAt = createVec3(); // the moving point's position, reused every frame
  const turning = createQuat(); // the turn so far, reused every frame
  return {
    host,
    update(m) {
      current = m;
      moving.visible = false;
      traced.visible = false;
      build(m);
      drag?.update(m);
      host.requestRender();
    },
    showTurn(t) {
      const done = t >= 1;
      moving.visible = !done;
      traced.visible = !done && t > 0 && current.radius > 1e-9;
      // turnAt is a unit quaternion, so the cheaper rotation formula applies
      toThreeVector3(
        rotateVectorFastTo(movingAt, turnAtTo(turning, current, t), current.point),
        moving.position,
      );
      if (traced.visible) showTubePrefix(traced, t);
      host.requestRender();
    },
    dispose() {
      drag?.dispose();
      orbit.dispose();
      host.dispose();
      disposeTree(scene);
    },
  };
}
