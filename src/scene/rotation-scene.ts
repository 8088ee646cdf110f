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
import { arcPoints, turnAt, turnAtTo, type RotationModel } from './rotation-model';
import type { RendererHost } from './renderer-host';
import { attachRotationDrag, type RotationDragCallbacks } from './rotation-drag';
import {
  COLORS,
  type StageOptions,
  aimArrow,
  beforeNextRender,
  createStage,
  disposeTree,
  labelledDot,
  makeAxes,
  makeDashedArrow,
  makeLabel,
  makeTube,
  material,
  setTubePoints,
  showTubePrefix,
  textColor,
} from './scene-kit';
import { toThreeVector3 } from './three-adapter';

export interface RotationSceneOptions extends StageOptions {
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

/** A tube to be moved by `setTubePoints`, added to `parent`. */
function addTube(parent: THREE.Object3D, color: number, radius: number, opacity = 1): THREE.Mesh {
  const mesh = makeTube([vec3(0, 0, 0), vec3(1, 0, 0)], color, radius, opacity);
  parent.add(mesh);
  return mesh;
}

/**
 * The rotation axis through the origin with the arrow along +n̂ (the thumb of the right hand) and
 * its label: dashed, thinner than the coordinate axes and longer, so a coordinate arrow along it
 * stays in sight. Turned in place; built again only when its length changed.
 */
function axisPart(parent: THREE.Object3D, ink: string) {
  let axis: { arrow: THREE.Group; reach: number } | null = null;
  const nLabel = makeLabel('n', ink, 0.55);
  parent.add(nLabel);
  return (m: RotationModel) => {
    const reach = axisReach(m);
    if (axis?.reach !== reach) {
      if (axis) {
        parent.remove(axis.arrow);
        disposeTree(axis.arrow);
      }
      const arrow = makeDashedArrow(vec3(0, -reach, 0), vec3(0, reach, 0), COLORS.axis);
      axis = { arrow, reach };
      parent.add(arrow);
    }
    aimArrow(axis.arrow, scaleVec3(m.axis, -reach), scaleVec3(m.axis, reach));
    toThreeVector3(scaleVec3(m.axis, reach * 1.07), nLabel.position);
  };
}

/** p and p′ with their labels, and faint lines from the origin: the vectors p and p′ (equal length, §3.3). */
function pointsPart(parent: THREE.Object3D, ink: string, sphere: THREE.BufferGeometry) {
  const dot = (color: number, name: string) =>
    labelledDot(parent, { shape: sphere, color, size: 0.15, name, ink, labelHeight: 0.55, lift: 0.45 });
  const [point, image] = [dot(COLORS.point, 'p'), dot(COLORS.image, 'p′')];
  const [toPoint, toImage] = [
    addTube(parent, COLORS.point, 0.018, 0.45),
    addTube(parent, COLORS.image, 0.018, 0.45),
  ];
  return (m: RotationModel) => {
    point.show(m.point);
    image.show(m.image);
    setTubePoints(toPoint, [vec3(0, 0, 0), m.point]);
    setTubePoints(toImage, [vec3(0, 0, 0), m.image]);
  };
}

/**
 * The whole circle p runs on (faint), the arc of this turn (strong) with the radii from the
 * circle's centre and the angle, and the arc traced while playing (the whole arc, shown up to t by
 * its draw range; hidden until then). Nothing of it is shown for a turn that leaves p in place.
 */
function circlePart(parent: THREE.Object3D, ink: string, formatAngle: (degrees: number) => string) {
  const fullCircle = addTube(parent, COLORS.arc, 0.012, 0.35);
  const arc = addTube(parent, COLORS.arc, 0.04);
  const traced = addTube(parent, COLORS.highlight, 0.06);
  const radii = [addTube(parent, COLORS.arc, 0.015, 0.6), addTube(parent, COLORS.arc, 0.015, 0.6)];
  const angleLabel = makeLabel('', ink, 0.5);
  parent.add(angleLabel);
  traced.visible = false;
  const draw = (m: RotationModel) => {
    setTubePoints(fullCircle, arcPoints({ ...m, angle: 2 * Math.PI }, 96));
    const arcAt = arcPoints(m, 64);
    setTubePoints(arc, arcAt);
    setTubePoints(traced, arcAt);
    setTubePoints(radii[0]!, [m.centre, m.point]);
    setTubePoints(radii[1]!, [m.centre, m.image]);
    // the angle at the arc's middle
    const middle = rotateVector(turnAt(m, 0.5), m.point);
    const outward = normalizeVec3(subVec3(middle, m.centre));
    angleLabel.setText(formatAngle((m.angle * 180) / Math.PI));
    toThreeVector3(addVec3(middle, scaleVec3(outward, 0.7)), angleLabel.position);
  };
  return {
    traced,
    show(m: RotationModel) {
      const turns = m.radius > 1e-9;
      for (const mesh of [fullCircle, arc, ...radii, angleLabel]) mesh.visible = turns;
      if (turns) draw(m);
    },
  };
}

/**
 * What changes with the model, built once and moved by `show`: the axis, p and p′, the circle.
 * Only the tubes get new geometry.
 */
function dynamicPart(parent: THREE.Object3D, ink: string, formatAngle: (degrees: number) => string) {
  const showAxis = axisPart(parent, ink);
  const showPoints = pointsPart(parent, ink, new THREE.SphereGeometry(1, 24, 16));
  const circle = circlePart(parent, ink, formatAngle);
  return {
    traced: circle.traced,
    show(m: RotationModel) {
      showAxis(m);
      showPoints(m);
      circle.show(m);
    },
  };
}

export function createRotationScene(
  container: HTMLElement,
  model: RotationModel,
  options: RotationSceneOptions,
): RotationScene {
  const ink = textColor(container);
  const stage = createStage(container, options, { position: vec3(17, 12.5, 10), target: vec3(0, 0, 2.5) });
  const { scene, camera, host } = stage;

  scene.add(makeAxes(AXIS_LENGTH, ink));
  const dynamic = dynamicPart(scene, ink, options.formatAngle);
  const sphere = new THREE.SphereGeometry(1, 24, 16);
  const moving = new THREE.Mesh(sphere, material(COLORS.highlight, { emissive: 0x553c00 }));
  moving.scale.setScalar(0.17);
  moving.visible = false;
  scene.add(moving);
  let current = model;
  const drag = options.drag
    ? attachRotationDrag(host, camera, options.drag, {
        model: () => current,
        reach: () => axisReach(current),
      })
    : null;

  dynamic.show(model);
  drag?.update(model);
  // A new model is drawn just before the next frame: several inputs in one frame (or moves of a
  // drag) cost one update, and the page paints an input's answer before the scene follows.
  const showModel = beforeNextRender(scene, (m: RotationModel) => dynamic.show(m));
  const movingAt = createVec3(); // the moving point's position, reused every frame
  const turning = createQuat(); // the turn so far, reused every frame
  return {
    host,
    update(m) {
      current = m;
      moving.visible = false;
      dynamic.traced.visible = false;
      showModel.set(m);
      drag?.update(m);
      host.requestRender();
    },
    showTurn(t) {
      showModel.flush(); // the traced arc below must be the current model's
      const done = t >= 1;
      const traced = dynamic.traced;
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
      stage.dispose();
    },
  };
}
