/**
 * Posing a keyframe in the interpolation scene: while a keyframe is being posed, each of the four
 * aeroplanes sits inside an arcball (its faint sphere, with three great circles that turn with the
 * pose); dragging any of them turns the posed keyframe. At a keyframe all four methods agree, so all
 * four show the same pose. While no keyframe is posed the balls are hidden and a press on an
 * aeroplane orbits the camera as before.
 */
import * as THREE from 'three';
import type { Quat, Vec3 } from '../math';
import { arcballHandle, arcballRings } from './arcball-handle';
import type { InterpolationMethod } from './interpolation-model';
import type { RendererHost } from './renderer-host';
import { attachSceneDrag } from './scene-drag';
import { disposeTree } from './scene-kit';
import { toThreeQuaternion, toThreeVector3 } from './three-adapter';

export interface PoseDragCallbacks {
  /** The posed keyframe was turned into `q` (the drag applied after the pose at its start). */
  turn(q: Quat): void;
  /** A drag ended (the view writes the URL at once). */
  end(): void;
}

export interface PoseLane {
  readonly method: InterpolationMethod;
  readonly centre: Vec3;
  /** The faint sphere about the aeroplane: what a press must hit. */
  readonly sphere: THREE.Mesh;
  readonly color: number;
}

export function attachPoseDrag(
  host: RendererHost,
  lanes: readonly PoseLane[],
  radius: number,
  report: PoseDragCallbacks,
) {
  let posed: Quat | null = null;
  const balls = lanes.map((lane) => {
    const rings = arcballRings({ radius, tube: 0.018, segments: 72, color: lane.color, opacity: 0.6 });
    toThreeVector3(lane.centre, rings.position);
    rings.visible = false;
    host.scene.add(rings);
    return rings;
  });
  const drag = attachSceneDrag(
    host,
    host.camera,
    lanes.map((lane) =>
      arcballHandle({
        name: lane.method,
        camera: host.camera,
        canvas: host.canvas,
        targets: () => [lane.sphere],
        centre: lane.centre,
        radius,
        start: () => posed,
        turn: (q) => report.turn(q),
        end: () => report.end(),
      }),
    ),
  );
  return {
    /** Shows the balls turned to `q`, the posed keyframe, or hides them (null: nothing posed). */
    pose(q: Quat | null) {
      posed = q;
      for (const rings of balls) {
        rings.visible = q !== null;
        if (q) toThreeQuaternion(q, rings.quaternion);
      }
      drag.publish();
    },
    get dragging() {
      return drag.dragging;
    },
    dispose() {
      drag.dispose();
      for (const rings of balls) {
        host.scene.remove(rings);
        disposeTree(rings);
      }
    },
  };
}
