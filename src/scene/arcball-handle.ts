/**
 * An arcball as a drag handle (Shoemake's, src/math/arcball.ts): a press on one of its targets
 * grabs the ball about `centre`; moving the pointer turns the orientation it started from by the
 * arcball's turn, given in world coordinates through the camera's frame. The turn depends only on
 * where the drag started and where the pointer is now, so dragging back undoes it exactly.
 */
import * as THREE from 'three';
import { arcballRotation, frameTurnToWorld, mul, normalize, type Quat, type Vec3 } from '../math';
import { arcballOnScreen, type DragHandle } from './scene-drag';

export interface ArcballHandleOptions {
  /** Its name in `data-handles` and `data-dragging`. */
  readonly name: string;
  readonly camera: THREE.Camera;
  readonly canvas: HTMLCanvasElement;
  /** What a press must hit. */
  readonly targets: () => readonly THREE.Object3D[];
  readonly centre: Vec3;
  /** The ball's radius in world units. */
  readonly radius: number;
  /** The orientation a drag starts from, or null while the ball may not be turned (hidden then). */
  readonly start: () => Quat | null;
  /** Each new orientation during a drag. */
  readonly turn: (q: Quat) => void;
  readonly end: () => void;
}

export function arcballHandle(o: ArcballHandleOptions): DragHandle {
  const onScreen = () => arcballOnScreen(o.camera, o.canvas, o.centre, o.radius);
  return {
    name: o.name,
    targets: o.targets,
    anchor: () => (o.start() ? o.centre : null),
    extra: () => ({ r: Math.round(onScreen().r * 10) / 10 }),
    begin(_hit, pointer) {
      const start = o.start();
      if (!start) return null;
      const arcball = onScreen();
      const from = arcball.pointAt(pointer);
      return {
        move(next) {
          const turn = frameTurnToWorld(arcballRotation(from, arcball.pointAt(next)), arcball.frame);
          o.turn(normalize(mul(turn, start)));
        },
        end: o.end,
      };
    },
  };
}

/** The arcball's visible part: its three great circles (thin tori, `tube` thick), to be turned by q. */
export function arcballRings(o: {
  readonly radius: number;
  readonly tube: number;
  readonly segments: number;
  readonly color: number;
  readonly opacity: number;
}): THREE.Group {
  const group = new THREE.Group();
  const ink = new THREE.MeshBasicMaterial({ color: o.color, transparent: true, opacity: o.opacity });
  const circle = new THREE.TorusGeometry(o.radius, o.tube, 6, o.segments);
  for (const turn of [
    (m: THREE.Mesh) => m,
    (m: THREE.Mesh) => (m.rotation.x = Math.PI / 2),
    (m: THREE.Mesh) => (m.rotation.y = Math.PI / 2),
  ]) {
    const ring = new THREE.Mesh(circle, ink);
    turn(ring);
    group.add(ring);
  }
  return group;
}
