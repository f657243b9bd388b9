// An X display for the engines: a virtual one (Xvfb) when it is installed, else the one the session
// already has ($DISPLAY), else none (the suite then skips both engines and says why).
import { spawn, type ChildProcess } from 'node:child_process';
import { findEngines } from '../../scripts/browser.mjs';

export interface Display {
  /** The display's name for $DISPLAY (":99"), or undefined if there is none. */
  readonly name: string | undefined;
  readonly source: string;
  stop(): void;
}

/** Starts Xvfb on a free display number (it picks one and writes it to us), or falls back to $DISPLAY. */
export async function startDisplay(): Promise<Display> {
  const xvfb = findEngines().xvfb;
  if (!xvfb) return { name: process.env.DISPLAY, source: process.env.DISPLAY ? '$DISPLAY' : 'none', stop() {} };
  // -displayfd: Xvfb chooses a display number that is free and writes it to that descriptor once it accepts clients.
  const child: ChildProcess = spawn(xvfb, ['-displayfd', '3', '-screen', '0', '1920x1200x24', '-nolisten', 'tcp'], { stdio: ['ignore', 'ignore', 'pipe', 'pipe'] });
  process.once('exit', () => child.kill());
  const number = await new Promise<string>((resolve, reject) => {
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error(`Xvfb gave no display in 10 s: ${err.trim()}`)), 10_000);
    child.stdio[2]!.on('data', (d: Buffer) => (err += d.toString()));
    child.stdio[3]!.on('data', (d: Buffer) => {
      out += d.toString();
      if (out.includes('\n')) {
        clearTimeout(timer);
        resolve(out.trim());
      }
    });
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`Xvfb exited (${code}): ${err.trim()}`));
    });
  });
  return { name: `:${number}`, source: `Xvfb (${xvfb})`, stop: () => void child.kill() };
}
