/**
 * Dragging the gimbal's rings: a press on a ring (raycast) and a drag turn that ring about its own
 * pivot, i.e. change its own angle (outer γ about x, middle β, inner α; see gimbal-model.ts). The
 * angle is read as the pointer's angle about the pivot axis on the ring's plane, so the ring
 * follows the pointer round; a ring seen edge-on is read on the plane facing the camera instead.
 */
import * as THREE from 'three';
import { cross, dotVec3, lengthVec3, normalizeVec3, radToDeg, vec3, type Vec3 } from '../math';
import type { GimbalModel } from './gimbal-model';
import type { RendererHost } from './renderer-host';
import {
  attachSceneDrag,
  onViewPlane,
  toScreen,
  type DragHandle,
  type PointerAt,
  type SceneDrag,
} from './scene-drag';
import { fromThreeVector3, toThreeVector3 } from './three-adapter';
import type { EulerDegrees } from './view-params';

export type RingAngle = keyof EulerDegrees;

export interface GimbalDragCallbacks {
  /** The ring's angle (degrees) now, when its drag starts. */
  angle(ring: RingAngle): number;
  /** The dragged ring's new angle: within ±90° for β, wrapped into (−180°, 180°] for α and γ. */
  set(ring: RingAngle, degrees: number): void;
  /** A drag ended. */
  end(): void;
}

export interface DraggableRing {
  readonly angle: RingAngle;
  /** The ring's torus (what a press must hit). */
  readonly torus: THREE.Mesh;
}

/** Below this |cos| between the view ray and the pivot the ring's plane is too edge-on to read. */
const EDGE_ON = 0.25;

const pivotOf = (m: GimbalModel, ring: RingAngle): Vec3 =>
  ring === 'gamma' ? m.axisGamma : ring === 'beta' ? m.axisBeta : m.axisAlpha;

/** The angle (radians) of `point` about the unit axis `a`, from a fixed reference direction ⊥ a. */
function angleAbout(a: Vec3, point: Vec3): number {
  const helper = Math.abs(a.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
  const u = normalizeVec3(cross(helper, a));
  const w = cross(a, u);
  return Math.atan2(dotVec3(point, w), dotVec3(point, u));
}

/** β stops at the lock (±90°); α and γ go round, wrapped into (−180°, 180°]. */
export function ringAngle(ring: RingAngle, degrees: number): number {
  if (ring === 'beta') return Math.max(-90, Math.min(90, degrees));
  const wrapped = degrees - 360 * Math.ceil((degrees - 180) / 360);
  return wrapped === -180 ? 180 : wrapped;
}

export function attachGimbalDrag(
  host: RendererHost,
  camera: THREE.PerspectiveCamera,
  rings: readonly DraggableRing[],
  model: () => GimbalModel,
  report: GimbalDragCallbacks,
): SceneDrag {
  const everything = rings.map((r) => r.torus.parent ?? r.torus);
  const raycaster = new THREE.Raycaster();

  /** A point of the ring's centre line that is in front of everything else, for `data-handles`. */
  const visiblePoint = (torus: THREE.Mesh): Vec3 | null => {
    const { radius } = (torus.geometry as THREE.TorusGeometry).parameters;
    torus.updateWorldMatrix(true, false);
    const candidates = Array.from({ length: 24 }, (_, i) => {
      const t = (i / 24) * 2 * Math.PI;
      return new THREE.Vector3(radius * Math.cos(t), radius * Math.sin(t), 0).applyMatrix4(torus.matrixWorld);
    }).sort((p, q) => p.distanceTo(camera.position) - q.distanceTo(camera.position));
    for (const p of candidates) {
      raycaster.set(camera.position, p.clone().sub(camera.position).normalize());
      if (raycaster.intersectObjects(everything, true)[0]?.object === torus) return fromThreeVector3(p);
    }
    return null;
  };

  const handle = ({ angle: ring, torus }: DraggableRing): DragHandle => ({
    name: ring,
    targets: () => [torus],
    anchor: () => visiblePoint(torus),
    // the gimbal's centre on screen (cx, cy): a drag across the line to it turns the ring most
    extra: () => {
      const c = toScreen(vec3(0, 0, 0), camera, host.canvas);
      return { cx: Math.round(c.x * 10) / 10, cy: Math.round(c.y * 10) / 10 };
    },
    begin(_hit, pointer) {
      const a = pivotOf(model(), ring);
      const read = (p: PointerAt): number | null => {
        const facing = Math.abs(dotVec3(fromThreeVector3(p.ray.direction), a)) >= EDGE_ON;
        const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(toThreeVector3(a), new THREE.Vector3());
        const hit = facing ? p.ray.intersectPlane(plane, new THREE.Vector3()) : null;
        const at = hit ? fromThreeVector3(hit) : onViewPlane(p.ray, camera, vec3(0, 0, 0));
        if (!at) return null;
        // the part along the pivot says nothing about the angle about it
        const d = dotVec3(at, a);
        return lengthVec3(vec3(at.x - d * a.x, at.y - d * a.y, at.z - d * a.z)) > 1e-6
          ? angleAbout(a, at)
          : null;
      };
      const start = report.angle(ring);
      let last = read(pointer);
      let turned = 0;
      return {
        move(p) {
          const now = read(p);
          if (now === null || last === null) return void (last = now ?? last);
          // the step since the last move, the short way round
          turned += Math.atan2(Math.sin(now - last), Math.cos(now - last));
          last = now;
          report.set(ring, ringAngle(ring, Math.round((start + radToDeg(turned)) * 10) / 10));
        },
        end: () => report.end(),
      };
    },
  });
  return attachSceneDrag(host, camera, rings.map(handle));
}
