// Orbiting a pane's camera about its target with the mouse, a finger and the keyboard. Only turning is needed (no
// zoom, no pan, no inertia), so this is a few dozen lines rather than three.js's OrbitControls (8.5 KB gzipped):
// the camera moves on a sphere about the target, by azimuth about its up direction and by elevation, kept short of
// the poles, and always looks at the target. A drag across the pane's height turns it by a full turn, as
// OrbitControls does. A one-finger swipe keeps scrolling the page until the reader engages the view ("Turn with
// touch"); the mouse wheel scrolls the page too, so an article full of views never traps the reader.
import type { OrthographicCamera, PerspectiveCamera } from 'three';
import { Quaternion, Vector3 } from 'three';
import type { Vec3 } from '../math/index.ts';

const KEY_STEP = Math.PI / 24; // 7.5° a key press
/** How close to straight above or below the target the camera may come (a pole would make "up" undefined). */
const POLE = 1e-6;
const Y = new Vector3(0, 1, 0);

export class OrbitRig {
  private readonly target = new Vector3();
  private readonly home: { position: Vector3; target: Vector3 };
  /** From the camera's up direction to +y, where azimuth and elevation are measured, and back. */
  private readonly toYUp = new Quaternion();
  private readonly fromYUp = new Quaternion();
  private readonly offset = new Vector3();
  private drag: { id: number; x: number; y: number } | null = null;
  private touchEngaged = false;
  private enabled = true;

  private readonly onPointerDown = (e: PointerEvent): void => {
    if (!this.enabled || this.drag || (e.pointerType === 'touch' ? !this.touchEngaged : e.button !== 0)) return;
    this.drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
    this.element.setPointerCapture(e.pointerId);
  };
  private readonly onPointerMove = (e: PointerEvent): void => {
    if (e.pointerId !== this.drag?.id) return;
    const perPixel = (2 * Math.PI) / Math.max(1, this.element.clientHeight);
    this.turn((e.clientX - this.drag.x) * perPixel, (e.clientY - this.drag.y) * perPixel);
    this.drag.x = e.clientX;
    this.drag.y = e.clientY;
  };
  private readonly onPointerUp = (e: PointerEvent): void => {
    if (e.pointerId !== this.drag?.id) return;
    this.drag = null;
    if (this.element.hasPointerCapture(e.pointerId)) this.element.releasePointerCapture(e.pointerId);
  };
  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (!this.enabled || e.altKey || e.ctrlKey || e.metaKey) return;
    const step = e.shiftKey ? KEY_STEP * 3 : KEY_STEP;
    const turns: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    if (e.key === 'Home') this.reset();
    else if (turns[e.key]) this.turn(...turns[e.key]!);
    else return;
    e.preventDefault();
  };

  constructor(
    private readonly camera: PerspectiveCamera | OrthographicCamera,
    private readonly element: HTMLElement,
    target: Vec3,
    private readonly onChange: () => void,
  ) {
    this.target.set(target[0], target[1], target[2]);
    this.toYUp.setFromUnitVectors(camera.up, Y);
    this.fromYUp.copy(this.toYUp).invert();
    camera.lookAt(this.target);
    this.home = { position: camera.position.clone(), target: this.target.clone() };
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('pointermove', this.onPointerMove);
    element.addEventListener('pointerup', this.onPointerUp);
    element.addEventListener('pointercancel', this.onPointerUp);
    element.addEventListener('keydown', this.onKeyDown);
    this.setTouchEngaged(false);
  }

  /** Turns the camera about the target: `left` radians of azimuth (a drag to the right turns the scene right, the
   * camera left) and `up` radians of elevation (a drag down shows the scene from higher up). */
  private turn(left: number, up: number): void {
    const offset = this.offset.copy(this.camera.position).sub(this.target).applyQuaternion(this.toYUp);
    const r = offset.length();
    const azimuth = Math.atan2(offset.x, offset.z) - left;
    const polar = Math.min(Math.PI - POLE, Math.max(POLE, Math.acos(Math.min(1, Math.max(-1, offset.y / r))) - up));
    offset.set(r * Math.sin(polar) * Math.sin(azimuth), r * Math.cos(polar), r * Math.sin(polar) * Math.cos(azimuth));
    this.camera.position.copy(this.target).add(offset.applyQuaternion(this.fromYUp));
    this.camera.lookAt(this.target);
    this.onChange();
  }

  /** Turns orbiting on or off (a pane whose camera is sometimes fixed). */
  setEnabled(enabled: boolean): void {
    this.enabled = enabled;
    this.drag = null;
    this.setTouchEngaged(this.touchEngaged);
  }

  setTouchEngaged(engaged: boolean): void {
    this.touchEngaged = engaged;
    this.element.style.touchAction = engaged && this.enabled ? 'none' : 'pan-y pinch-zoom';
  }

  reset(): void {
    this.camera.position.copy(this.home.position);
    this.target.copy(this.home.target);
    this.camera.lookAt(this.target);
    this.onChange();
  }

  dispose(): void {
    this.element.removeEventListener('pointerdown', this.onPointerDown);
    this.element.removeEventListener('pointermove', this.onPointerMove);
    this.element.removeEventListener('pointerup', this.onPointerUp);
    this.element.removeEventListener('pointercancel', this.onPointerUp);
    this.element.removeEventListener('keydown', this.onKeyDown);
  }
}
