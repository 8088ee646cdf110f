/**
 * Direct manipulation in a scene: pressing on one of its handles (the point p, an arrow's tip, a
 * ring, the arcball) starts a drag of that handle; a press anywhere else is left to the camera's
 * orbit. Pointer events, so mouse, pen and touch behave alike; the pointer is captured, so a drag
 * that leaves the canvas goes on. Nothing is drawn here: each move calls the handle, whose scene
 * asks its host for one frame (drawing on demand, never a running loop).
 *
 * For tests and for scripts, the handles' positions on screen (CSS pixels from the canvas' top
 * left) are published in the canvas' `data-handles` attribute as JSON, a moment after the picture
 * last changed: `{"ball":{"x":…,"y":…,"r":…},"p":{"x":…,"y":…}}`.
 */
import * as THREE from 'three';
import { arcballPoint, vec3, type Frame, type Vec3 } from '../math';
import type { RendererHost } from './renderer-host';
import { toThreeVector3 } from './three-adapter';

/** Where a pointer is: its ray into the scene and its position on the canvas in CSS pixels. */
export interface PointerAt {
  readonly ray: THREE.Ray;
  readonly x: number;
  readonly y: number;
}

/** The moves and the end of one drag. */
export interface DragSession {
  move(pointer: PointerAt): void;
  end?(): void;
}

export interface DragHandle {
  /** Its name in `data-handles` and `data-dragging`. */
  readonly name: string;
  /** The meshes a press must hit (their children included). */
  targets(): readonly THREE.Object3D[];
  /** Starts a drag from a press that hit it at `hit`, or declines (null). */
  begin(hit: THREE.Intersection, pointer: PointerAt): DragSession | null;
  /** The point (world coordinates) where a test or script may press it, null when hidden. */
  anchor(): Vec3 | null;
  /** Extra numbers published with the anchor (e.g. the arcball's radius `r` on screen). */
  extra?(): Record<string, number>;
}

export interface SceneDrag {
  /** True while a handle is being dragged. */
  readonly dragging: boolean;
  /** Publishes the handles' screen positions again (after the scene changed without a frame). */
  publish(): void;
  dispose(): void;
}

const PUBLISH_DELAY_MS = 120;

/** The camera's right, up and back directions in world coordinates (its view frame). */
export function cameraFrame(camera: THREE.Camera): Frame {
  camera.updateMatrixWorld();
  const e = camera.matrixWorld.elements;
  const axis = (i: number) => {
    const v = vec3(e[i]!, e[i + 1]!, e[i + 2]!);
    const n = Math.hypot(v.x, v.y, v.z);
    return vec3(v.x / n, v.y / n, v.z / n);
  };
  return { right: axis(0), up: axis(4), back: axis(8) };
}

/** A world point on the canvas, in CSS pixels from its top left (and its depth in clip space). */
export function toScreen(point: Vec3, camera: THREE.Camera, canvas: HTMLCanvasElement) {
  const v = toThreeVector3(point).project(camera);
  return { x: ((v.x + 1) / 2) * canvas.clientWidth, y: ((1 - v.y) / 2) * canvas.clientHeight, depth: v.z };
}

/**
 * The arcball of a ball with world centre `centre` and radius `radius`: the ball point (view
 * coordinates, see src/math/arcball.ts) under a pointer, and the ball's radius on screen.
 */
export function arcballOnScreen(
  camera: THREE.Camera,
  canvas: HTMLCanvasElement,
  centre: Vec3,
  radius: number,
) {
  const frame = cameraFrame(camera);
  const c = toScreen(centre, camera, canvas);
  const rim = toScreen(
    vec3(centre.x + frame.up.x * radius, centre.y + frame.up.y * radius, centre.z + frame.up.z * radius),
    camera,
    canvas,
  );
  const r = Math.max(1, Math.hypot(rim.x - c.x, rim.y - c.y));
  return {
    frame,
    x: c.x,
    y: c.y,
    r,
    pointAt: (p: PointerAt) => arcballPoint((p.x - c.x) / r, (c.y - p.y) / r),
  };
}

/** Where `ray` meets the plane through `through` facing the camera, or null when it runs parallel. */
export function onViewPlane(ray: THREE.Ray, camera: THREE.Camera, through: Vec3): Vec3 | null {
  const { back } = cameraFrame(camera);
  const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(
    toThreeVector3(back),
    toThreeVector3(through),
  );
  const hit = ray.intersectPlane(plane, new THREE.Vector3());
  return hit ? vec3(hit.x, hit.y, hit.z) : null;
}

/**
 * Attaches the handles (first listed wins when several are hit) to the host's canvas. Registered in
 * the capture phase, so a press on a handle is taken before the orbit controls see it.
 */
export function attachSceneDrag(
  host: RendererHost,
  camera: THREE.PerspectiveCamera,
  handles: readonly DragHandle[],
): SceneDrag {
  const { canvas } = host;
  canvas.style.touchAction = 'none';
  const raycaster = new THREE.Raycaster();
  let session: { id: number; drag: DragSession } | null = null;

  const pointerAt = (event: PointerEvent): PointerAt => {
    const rect = canvas.getBoundingClientRect();
    const x = event.clientX - rect.left;
    const y = event.clientY - rect.top;
    const ndc = new THREE.Vector2((x / rect.width) * 2 - 1, 1 - (y / rect.height) * 2);
    raycaster.setFromCamera(ndc, camera);
    return { ray: raycaster.ray.clone(), x, y };
  };
  const pick = (pointer: PointerAt) => {
    raycaster.ray.copy(pointer.ray);
    for (const handle of handles) {
      const hit = raycaster.intersectObjects([...handle.targets()], true)[0];
      if (hit) return { handle, hit };
    }
    return null;
  };

  const onDown = (event: PointerEvent) => {
    if (session) return void event.stopImmediatePropagation(); // a second finger during a drag
    if (event.pointerType === 'mouse' && event.button !== 0) return;
    const pointer = pointerAt(event);
    const picked = pick(pointer);
    const drag = picked?.handle.begin(picked.hit, pointer);
    if (!picked || !drag) return;
    event.stopImmediatePropagation();
    event.preventDefault();
    canvas.setPointerCapture(event.pointerId);
    session = { id: event.pointerId, drag };
    canvas.dataset.dragging = picked.handle.name;
    canvas.style.cursor = 'grabbing';
  };
  const onMove = (event: PointerEvent) => {
    if (session && event.pointerId === session.id) return session.drag.move(pointerAt(event));
    if (!session && event.pointerType === 'mouse' && event.buttons === 0) {
      canvas.style.cursor = pick(pointerAt(event)) ? 'grab' : '';
    }
  };
  const onUp = (event: PointerEvent) => {
    if (!session || event.pointerId !== session.id) return;
    const { drag } = session;
    session = null;
    delete canvas.dataset.dragging;
    canvas.style.cursor = '';
    if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
    drag.end?.();
  };
  canvas.addEventListener('pointerdown', onDown, { capture: true });
  canvas.addEventListener('pointermove', onMove);
  canvas.addEventListener('pointerup', onUp);
  canvas.addEventListener('pointercancel', onUp);

  let timer: ReturnType<typeof setTimeout> | null = null;
  const publishNow = () => {
    timer = null;
    if (!canvas.isConnected) return;
    const out: Record<string, Record<string, number>> = {};
    for (const handle of handles) {
      const at = handle.anchor();
      if (!at) continue;
      const { x, y } = toScreen(at, camera, canvas);
      out[handle.name] = { x: Math.round(x * 10) / 10, y: Math.round(y * 10) / 10, ...handle.extra?.() };
    }
    canvas.dataset.handles = JSON.stringify(out);
  };
  const publish = () => {
    if (timer) clearTimeout(timer);
    timer = setTimeout(publishNow, PUBLISH_DELAY_MS);
  };
  const scene = host.scene;
  // three calls this after every frame it draws of the scene (Object3D's own one does nothing)
  scene.onAfterRender = publish;
  publish();

  return {
    get dragging() {
      return session !== null;
    },
    publish,
    dispose() {
      if (timer) clearTimeout(timer);
      scene.onAfterRender = () => {};
      canvas.removeEventListener('pointerdown', onDown, { capture: true });
      canvas.removeEventListener('pointermove', onMove);
      canvas.removeEventListener('pointerup', onUp);
      canvas.removeEventListener('pointercancel', onUp);
    },
  };
}
