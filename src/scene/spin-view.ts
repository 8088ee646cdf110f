// The home page's live view: an object whose orientation is slerped back and forth between two
// rotations. The orientation is computed by src/math; three.js only draws it.
import * as THREE from 'three';
import { fromAxisAngle, slerp, vec3, type Quat } from '../math';
import { toThreeQuaternion } from './three-adapter';

export interface SpinView {
  /** Current orientation as the scene shows it. */
  readonly orientation: () => Quat;
  dispose(): void;
}

const START = fromAxisAngle(vec3(0, 1, 0), -Math.PI / 6);
const END = fromAxisAngle(vec3(1, 1, 0.3), (2 * Math.PI) / 3);
const PERIOD_MS = 6000;

/** Eases 0→1→0 over one period so the turn visibly slows at both keyframes. */
function pingPong(timeMs: number): number {
  const phase = (timeMs % PERIOD_MS) / PERIOD_MS;
  const t = phase < 0.5 ? phase * 2 : 2 - phase * 2;
  return t * t * (3 - 2 * t);
}

function makeObject(): THREE.Group {
  const group = new THREE.Group();
  const faces = [0xe4572e, 0xe4572e, 0x17bebb, 0x17bebb, 0xffc914, 0xffc914].map(
    (color) => new THREE.MeshStandardMaterial({ color, roughness: 0.45, metalness: 0.05 }),
  );
  group.add(new THREE.Mesh(new THREE.BoxGeometry(1.2, 0.8, 0.5), faces));
  // The object's own x, y, z axes (red, green, blue as in every 3D tool), so the turn is readable.
  const axes = [
    [new THREE.Vector3(1, 0, 0), 0xd62828],
    [new THREE.Vector3(0, 1, 0), 0x2a9d40],
    [new THREE.Vector3(0, 0, 1), 0x1d4ed8],
  ] as const;
  for (const [dir, color] of axes) {
    group.add(new THREE.ArrowHelper(dir, new THREE.Vector3(), 1.25, color, 0.2, 0.1));
  }
  return group;
}

/**
 * Mounts the view into `container`. Throws when WebGL is unavailable; the caller shows a message.
 * `onFrame` receives the orientation of every drawn frame (used for the live readout).
 */
export function mountSpinView(container: HTMLElement, onFrame: (q: Quat) => void): SpinView {
  // Checked first, because three.js logs to the console when it cannot get a context.
  if (!document.createElement('canvas').getContext('webgl2')) throw new Error('WebGL2 is not available');
  const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  container.append(renderer.domElement);

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 50);
  camera.position.set(2.6, 1.8, 3.4);
  camera.lookAt(0, 0, 0);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const object = makeObject();
  scene.add(object);
  scene.add(new THREE.GridHelper(4, 8, 0x8899aa, 0xccd5dd).translateY(-1));

  let current = START;
  const resize = () => {
    const { clientWidth: w, clientHeight: h } = container;
    if (w === 0 || h === 0) return;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  const observer = new ResizeObserver(resize);
  observer.observe(container);
  resize();

  renderer.setAnimationLoop((time: number) => {
    current = slerp(START, END, pingPong(time));
    toThreeQuaternion(current, object.quaternion);
    renderer.render(scene, camera);
    onFrame(current);
  });

  return {
    orientation: () => current,
    dispose() {
      renderer.setAnimationLoop(null);
      observer.disconnect();
      renderer.dispose();
      renderer.domElement.remove();
    },
  };
}
