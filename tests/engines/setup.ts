// Before the smoke suite: one X display for both engines (display.ts) and the build served with the
// error probe (server.ts). Each engine's test says what it runs, or why it is skipped.
import { resolve } from 'node:path';
import { startDisplay } from './display.ts';
import { serveBuild } from './server.ts';

export const ENGINES_PORT = Number(process.env.ENGINES_PORT ?? 4330);

export default async function setup(): Promise<() => Promise<void>> {
  const dist = resolve(process.env.E2E_DIST ?? 'dist');
  const display = await startDisplay();
  const server = await serveBuild(dist, ENGINES_PORT);
  // The workers inherit these (they start after this).
  if (display.name) process.env.ENGINES_DISPLAY = display.name;
  console.log(`engines: serving ${dist} on port ${ENGINES_PORT}; X display ${display.name ?? 'none'} (${display.source})`);
  return async () => {
    await new Promise((r) => server.close(r));
    display.stop();
  };
}
