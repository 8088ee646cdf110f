/**
 * The rotation scene's handles: the arcball (a faint ball about the origin whose three great
 * circles show q; dragging it turns q, Shoemake's arcball from src/math/arcball.ts), the point p
 * (dragged on the plane through it facing the camera) and the tip of the axis arrow (dragged on
 * the plane through it facing the camera, the axis is the direction to the pointer). The scene
 * reports each new value; the view decides what to keep (fields, URL) and calls `update`.
 */
import * as THREE from 'three';
import { lengthVec3, normalizeVec3, scaleVec3, vec3, type Quat, type Vec3 } from '../math';
import type { RotationModel } from './rotation-model';
import type { RendererHost } from './renderer-host';
import { arcballHandle, arcballRings } from './arcball-handle';
import { attachSceneDrag, onViewPlane, type DragHandle } from './scene-drag';
import { COLORS, disposeTree } from './scene-kit';
import { toThreeQuaternion, toThreeVector3 } from './three-adapter';

export interface RotationDragCallbacks {
  /** The arcball was turned: the new rotation (the drag applied after the one at its start). */
  turn(q: Quat): void;
  /** p was moved here. */
  point(p: Vec3): void;
  /** The axis' tip was moved: the new unit axis. */
  axis(n: Vec3): void;
  /** A drag ended (the view writes the URL at once). */
  end(): void;
}

/** The arcball's radius: it holds the middle of the default view (0, 0, 2.5). */
export const BALL_RADIUS = 3;
/** Where the axis' knob sits on n̂: just outside the ball, so it is in view with the default camera. */
const KNOB_DISTANCE = BALL_RADIUS + 1.3;
/** p further out than this is not followed (a ray nearly along the plane would throw it far). */
const MAX_POINT = 30;
const BALL_COLOR = 0x0e7490;

/** The ball: a faint shell (what a press hits) and its three great circles, turned by q. */
function makeBall(): { ball: THREE.Group; shell: THREE.Mesh } {
  const shell = new THREE.Mesh(
    new THREE.SphereGeometry(BALL_RADIUS, 32, 16),
    new THREE.MeshBasicMaterial({ color: BALL_COLOR, transparent: true, opacity: 0.07, depthWrite: false }),
  );
  const ball = arcballRings({
    radius: BALL_RADIUS,
    tube: 0.025,
    segments: 96,
    color: BALL_COLOR,
    opacity: 0.55,
  });
  ball.add(shell);
  return { ball, shell };
}

/** An invisible sphere that makes a small thing easy to hit (with a finger too). */
function hitSphere(radius: number): THREE.Mesh {
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(radius, 12, 8), new THREE.MeshBasicMaterial());
  mesh.visible = false; // raycasts still find it
  return mesh;
}

export function attachRotationDrag(
  host: RendererHost,
  camera: THREE.PerspectiveCamera,
  report: RotationDragCallbacks,
  state: { model(): RotationModel; reach(): number },
) {
  const { ball, shell } = makeBall();
  const pointTarget = hitSphere(0.5);
  const tipTarget = hitSphere(0.7);
  // The knob on the axis: the arrow's tip may lie outside the picture, the knob does not.
  const knob = new THREE.Mesh(
    new THREE.SphereGeometry(0.2, 16, 12),
    new THREE.MeshStandardMaterial({ color: COLORS.axis, roughness: 0.4 }),
  );
  const knobTarget = hitSphere(0.55);
  knob.add(knobTarget);
  const handles = new THREE.Group();
  handles.add(ball, pointTarget, tipTarget, knob);
  host.scene.add(handles);
  const tip = () => scaleVec3(state.model().axis, state.reach());
  const knobAt = () => scaleVec3(state.model().axis, KNOB_DISTANCE);

  /** A handle dragged on the plane through `start` facing the camera. */
  const planeDrag = (
    name: string,
    targets: readonly THREE.Object3D[],
    start: () => Vec3,
    moved: (at: Vec3) => void,
  ): DragHandle => ({
    name,
    targets: () => targets,
    anchor: start,
    begin() {
      const through = start();
      return {
        move(pointer) {
          const at = onViewPlane(pointer.ray, camera, through);
          if (at) moved(at);
        },
        end: () => report.end(),
      };
    },
  });

  const pointHandle = planeDrag(
    'p',
    [pointTarget],
    () => state.model().point,
    (at) => {
      if (lengthVec3(at) <= MAX_POINT) report.point(at);
    },
  );
  const axisHandle = planeDrag('axis', [knob, tipTarget], knobAt, (at) => {
    if (lengthVec3(at) > 1e-6) report.axis(normalizeVec3(at));
  });
  const ballHandle = arcballHandle({
    name: 'ball',
    camera,
    canvas: host.canvas,
    targets: () => [shell],
    centre: vec3(0, 0, 0),
    radius: BALL_RADIUS,
    start: () => state.model().q,
    turn: (q) => report.turn(q),
    end: () => report.end(),
  });
  // p and the tip first: they lie inside or in front of the ball and must stay reachable.
  const drag = attachSceneDrag(host, camera, [pointHandle, axisHandle, ballHandle]);

  return {
    /** Moves the handles to a new model (the ball shows its q). */
    update(m: RotationModel) {
      toThreeQuaternion(m.q, ball.quaternion);
      toThreeVector3(m.point, pointTarget.position);
      toThreeVector3(tip(), tipTarget.position);
      toThreeVector3(knobAt(), knob.position);
      drag.publish();
    },
    dispose() {
      drag.dispose();
      host.scene.remove(handles);
      disposeTree(handles);
    },
  };
}
