// The two panes of gimbal-lock. "Gimbals": three nested rings (tori) on pins, the outer one on a
// fixed stand, the aircraft in the innermost; each ring's axis drawn through the centre in its
// colour, and near the lock the lost direction. "Quaternion": the same aircraft turned by q alone,
// with the three world axes it can be turned about.
import {
  BoxGeometry,
  Color,
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Sprite,
  TorusGeometry,
  Vector3,
} from 'three';
import { degToRad, type Vec3 } from '../../math/index.ts';
import { toQuaternion, toVector3 } from '../../stage/adapter.ts';
import { currentScheme } from '../../stage/palette.ts';
import { Aircraft, aircraftColours } from '../../stage/primitives/aircraft.ts';
import { circle, RotationAxis, setLabelAnchor, textLabel, type Track } from '../../stage/primitives/index.ts';
import { standardScene, type StandardSceneOptions } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { axisOf, type GimbalLockOutputs, type GimbalLockParams } from './index.ts';

/** Radii of the outer, middle and inner rings, and the aircraft's size (centre to nose). */
export const RING_RADII = [1.55, 1.3, 1.05] as const;
export const AIRCRAFT_SIZE = 0.78;
const TUBE = 0.04;
const Z = new Vector3(0, 0, 1);
const Y = new Vector3(0, 1, 0);

/** A ring (torus) whose colour and plane are set per order. */
class Ring extends Mesh {
  declare material: MeshLambertMaterial;
  constructor(track: Track, radius: number) {
    super(track(new TorusGeometry(radius, TUBE, 12, 120)), track(new MeshLambertMaterial()));
  }
  configure(colour: string, normal: Vec3): void {
    this.material.color.set(colour);
    this.quaternion.setFromUnitVectors(Z, toVector3(normal));
  }
}

/** Two pins on the line ±dir, from radius r0 out to r1 (where a ring meets its parent). */
class Pins extends Group {
  private readonly a: Mesh;
  private readonly b: Mesh;
  constructor(track: Track, r0: number, r1: number, colour: string, private readonly mid = (r0 + r1) / 2) {
    super();
    const material = track(new MeshLambertMaterial({ color: new Color(colour) }));
    const geometry = track(new CylinderGeometry(0.028, 0.028, r1 - r0 + TUBE, 12));
    this.a = new Mesh(geometry, material);
    this.b = new Mesh(geometry, material);
    this.add(this.a, this.b);
  }
  configure(dir: Vec3): void {
    [this.a, this.b].forEach((m, i) => {
      const d = toVector3(dir).multiplyScalar(i === 0 ? 1 : -1);
      m.quaternion.setFromUnitVectors(Y, d);
      m.position.copy(d.multiplyScalar(this.mid));
    });
  }
}

/** A thin rod through the origin along ±dir, for a ring's axis. */
class AxisRod extends Mesh {
  declare material: MeshBasicMaterial;
  constructor(track: Track, half: number) {
    super(track(new CylinderGeometry(0.009, 0.009, 2 * half, 8)), track(new MeshBasicMaterial({ transparent: true, opacity: 0.85 })));
  }
  set(dir: Vec3, colour: string): this {
    this.material.color.set(colour);
    this.quaternion.setFromUnitVectors(Y, toVector3(dir).normalize());
    return this;
  }
}

/** Frees a label made by textLabel (its texture and material; sprites share one geometry, kept). */
function disposeLabel(sprite: Sprite): void {
  sprite.material.map?.dispose();
  sprite.material.dispose();
  sprite.removeFromParent();
}

/** Both panes see their aircraft from the same place, lit. */
const PANE_SCENE: StandardSceneOptions = { eye: [5.2, 4.3, 2.2], lights: true };

export function createView({ track }: ViewTools): DemoView<GimbalLockParams, GimbalLockOutputs> {
  // ---- pane 1: the gimbals
  const gimbalView = standardScene(track, { ...PANE_SCENE, axes: false });
  const { palette, halo } = gimbalView;
  const gimbalScene = gimbalView.scene;
  const colourOf: Record<string, string> = { X: palette.x, Y: palette.y, Z: palette.z };
  const craftColours = aircraftColours(currentScheme(), palette.accent);

  const outer = new Group();
  const middle = new Group();
  const inner = new Group();
  outer.add(middle);
  middle.add(inner);
  const craft = new Aircraft(track, craftColours, { size: AIRCRAFT_SIZE, noseOnTop: true });
  inner.add(craft);
  const [r1, r2, r3] = RING_RADII;
  const rings = [new Ring(track, r1), new Ring(track, r2), new Ring(track, r3)] as const;
  const pinsOuter = new Pins(track, r2, r1, palette.neutral);
  const pinsMiddle = new Pins(track, r3, r2, palette.neutral);
  const stand = new Pins(track, r1, r1 + 0.32, palette.neutral);
  outer.add(rings[0], pinsOuter);
  middle.add(rings[1], pinsMiddle);
  inner.add(rings[2]);
  const blockGeometry = track(new BoxGeometry(0.16, 0.16, 0.16));
  const blockMaterial = track(new MeshLambertMaterial({ color: new Color(palette.neutral) }));
  const blocks = [new Mesh(blockGeometry, blockMaterial), new Mesh(blockGeometry, blockMaterial)];
  const rods = [new AxisRod(track, r1 + 0.55), new AxisRod(track, r1 + 0.42), new AxisRod(track, r1 + 0.3)] as const;
  const lost = new RotationAxis(track, palette.accent, { radius: 0.014, headLength: 0.13, headRadius: 0.045, label: 'lost', labelHalo: halo, tailOpacity: 0.6 });
  gimbalScene.add(outer, stand, ...blocks, ...rods, lost);
  let builtOrder = '';
  let labels: Sprite[] = [];

  /** Sets the rings' planes, colours and labels for an order (the axes depend on it). */
  function configure(order: string): void {
    builtOrder = order;
    const A = [axisOf(order[0]!), axisOf(order[1]!), axisOf(order[2]!)] as const;
    const colours = [colourOf[order[0]!]!, colourOf[order[1]!]!, colourOf[order[2]!]!];
    // Each ring's plane holds its own axis and its child's axis, so at rest the three are at right angles.
    rings[0].configure(colours[0]!, A[2]);
    rings[1].configure(colours[1]!, A[0]);
    rings[2].configure(colours[2]!, A[1]);
    pinsOuter.configure(A[1]);
    pinsMiddle.configure(A[2]);
    // The stand: the outer ring's pins go into two fixed blocks on the world axis.
    stand.configure(A[0]);
    blocks.forEach((b, i) => b.position.copy(toVector3(A[0]).multiplyScalar((i === 0 ? 1 : -1) * (r1 + 0.38))));
    for (const l of labels) disposeLabel(l);
    const letters = [order[0]!.toLowerCase(), order[1]!.toLowerCase(), order[2]!.toLowerCase()];
    const names = [`yaw ψ (${letters[0]})`, `pitch θ (${letters[1]})`, `roll φ (${letters[2]})`];
    const groups = [outer, middle, inner];
    // Each label sits on its ring, at an angle from the ring's axis towards its child's axis chosen
    // so that the three labels stay apart when two rings line up.
    const spots = [degToRad(38), degToRad(-42), degToRad(125)];
    labels = names.map((name, i) => {
      const sprite = textLabel(track, name, colours[i]!, 0.2, halo);
      const u = A[i]!;
      const v = A[(i + 1) % 3]!;
      const r = RING_RADII[i]! + 0.04;
      const c = Math.cos(spots[i]!) * r;
      const sn = Math.sin(spots[i]!) * r;
      sprite.position.set(u[0] * c + v[0] * sn, u[1] * c + v[1] * sn, u[2] * c + v[2] * sn);
      setLabelAnchor(sprite, sprite.position.x, sprite.position.y, sprite.position.z);
      sprite.center.set(0.5, -0.2);
      groups[i]!.add(sprite);
      return sprite;
    });
    rods.forEach((rod, i) => rod.material.color.set(colours[i]!));
  }

  // ---- pane 2: the quaternion
  const quatView = standardScene(track, { ...PANE_SCENE, axes: { letters: ['x', 'y', 'z'], length: 1.45 } });
  const quatScene = quatView.scene;
  quatScene.add(circle(track, palette.x, 1.2, [1, 0, 0], 0.35), circle(track, palette.y, 1.2, [0, 1, 0], 0.35), circle(track, palette.z, 1.2, [0, 0, 1], 0.35));
  const quatCraft = new Aircraft(track, craftColours, { size: AIRCRAFT_SIZE, noseOnTop: true });
  quatScene.add(quatCraft);

  return {
    panes: [
      gimbalView.pane('Euler angles: three gimbal rings', { name: 'gimbal', size: 'inset' }),
      quatView.pane('One quaternion, turned about world axes', { name: 'quaternion', size: 'inset' }),
    ],
    update(p, o) {
      if (p.order !== builtOrder) configure(p.order);
      const [A1, A2, A3] = [axisOf(p.order[0]!), axisOf(p.order[1]!), axisOf(p.order[2]!)];
      outer.quaternion.setFromAxisAngle(toVector3(A1), degToRad(p.yaw));
      middle.quaternion.setFromAxisAngle(toVector3(A2), degToRad(p.pitch));
      inner.quaternion.setFromAxisAngle(toVector3(A3), degToRad(p.roll));
      const colours = [colourOf[p.order[0]!]!, colourOf[p.order[1]!]!, colourOf[p.order[2]!]!];
      rods[0].set(o.axisOuter, colours[0]!);
      rods[1].set(o.axisMiddle, colours[1]!);
      rods[2].set(o.axisInner, colours[2]!);
      const showLost = o.state !== 'free';
      lost.visible = showLost;
      if (showLost) lost.set(o.lostAxis, 1.6);
      toQuaternion(o.q, quatCraft.quaternion);
    },
  };
}
