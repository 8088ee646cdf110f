// The calculator's small 3D preview: an aeroplane turned by the result read as a rotation. The
// turn is slerped from the identity to q/‖q‖ (src/math), then held, then shown again; three.js
// only draws what src/math computes.
import * as THREE from 'three';
import { IDENTITY, createQuat, normalize, slerpTo, vec3, type Quat } from '../math';
import { createRendererHost } from './renderer-host';
import { addLights, disposeTree, makeAirplane, makeAxes, makeCamera, textColor } from './scene-kit';
import { toThreeQuaternion } from './three-adapter';

const TURN_MS = 2400;
const HOLD_MS = 1600;

export interface OrientationView {
  /** Shows the rotation of `q` (any non-zero quaternion; it is normalized), or the identity for null. */
  setTarget(q: Quat | null): void;
  dispose(): void;
}

export interface OrientationOptions {
  readonly label: string;
  readonly lostMessage: string;
  /**
   * Called with the orientation drawn in each frame. During the turn the same object is passed every
   * frame with new values: read it at once, do not keep it. (A readout of the numbers should show
   * the target's, which stay still, not these.)
   */
  readonly onFrame?: (q: Quat) => void;
  /** No animation: the final orientation at once (prefers-reduced-motion). */
  readonly still: boolean;
}

/** Smoothstep easing, so the turn starts and ends at rest. */
const ease = (t: number) => t * t * (3 - 2 * t);

export function mountOrientationView(container: HTMLElement, options: OrientationOptions): OrientationView {
  const scene = new THREE.Scene();
  addLights(scene);
  // Larger labels than the default (a twelfth of an axis): in the small preview that is a speck.
  scene.add(makeAxes(1.6, textColor(container), 0.035, 0.3));
  const plane = makeAirplane();
  scene.add(plane);
  const camera = makeCamera(vec3(3.4, 2.6, 2.2));
  const host = createRendererHost(container, scene, camera, {
    label: options.label,
    lostMessage: options.lostMessage,
  });

  let target: Quat = IDENTITY;
  let elapsed = 0;
  const turned = createQuat(); // the animation's orientation, reused every frame
  const show = (q: Quat) => {
    toThreeQuaternion(q, plane.quaternion);
    options.onFrame?.(q);
  };
  const animate = (deltaMs: number) => {
    elapsed = (elapsed + deltaMs) % (TURN_MS + HOLD_MS);
    show(slerpTo(turned, IDENTITY, target, ease(Math.min(1, elapsed / TURN_MS))));
    return true;
  };

  return {
    setTarget(q) {
      target = q ? normalize(q) : IDENTITY;
      elapsed = 0;
      if (options.still) {
        show(target);
        host.requestRender();
      } else {
        host.setAnimation(animate);
      }
    },
    dispose() {
      host.dispose();
      disposeTree(scene);
    },
  };
}
