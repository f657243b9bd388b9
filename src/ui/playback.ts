// The play button of an angle or a number: sweeps the value from where it is (or from min, when it is
// at max already) to max in playSeconds, one change a frame with the source 'animation', then stops.
// Only ever started by the reader; any other change the reader makes stops it first.
import type { AnyParams } from '../demos/contract.ts';
import type { Schema } from '../params/schema.ts';
import type { Store } from '../params/store.ts';

export interface Playback {
  /** Plays `name`, or stops it if it is the one playing. */
  readonly toggle: (name: string) => void;
  stop(): void;
}

/**
 * `setPlaying` shows a play button's state; `stopped` runs after every stop (the host speaks the
 * result), with `atEnd` when the sweep reached max by itself.
 */
export function createPlayback(
  schema: Schema,
  store: Store<AnyParams>,
  setPlaying: (name: string, playing: boolean) => void,
  stopped: (atEnd: boolean) => void,
): Playback {
  let playing: string | null = null;
  let frame = 0;

  function stop(atEnd = false): void {
    if (playing === null) return;
    cancelAnimationFrame(frame);
    setPlaying(playing, false);
    playing = null;
    stopped(atEnd);
  }

  function start(name: string): void {
    const spec = schema.find((s) => s.name === name);
    if (!spec || (spec.kind !== 'angle' && spec.kind !== 'number') || !spec.playSeconds) return;
    stop();
    playing = name;
    setPlaying(name, true);
    const rate = (spec.max - spec.min) / spec.playSeconds;
    let value = store.get()[name] as number;
    if (value >= spec.max) value = spec.min;
    let last = performance.now();
    const step = (now: number): void => {
      if (playing !== name) return;
      value = Math.min(spec.max, value + (rate * (now - last)) / 1000);
      last = now;
      store.set({ [name]: Number(value.toFixed(3)) }, 'animation');
      if (value >= spec.max) return stop(true);
      frame = requestAnimationFrame(step);
    };
    frame = requestAnimationFrame(step);
  }

  return { toggle: (name) => (playing === name ? stop() : start(name)), stop: () => stop() };
}
