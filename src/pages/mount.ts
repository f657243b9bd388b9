// Mounting demos by id: loads the definition (and, through the host, its panel and view) and mounts it.
// Shared by the article, which mounts each demo as it nears the viewport, and the embed page.
// Keeps the page's mounted demos, and offers the leak test a way to unmount and remount one in
// place (window.__quaternionExplainerDemos, documented in the README with the test hook).
import type { AnyParams } from '../demos/contract.ts';
import { loadDemo } from '../demos/registry.ts';
import type { MountedDemo } from '../ui/demo-api.ts';
import { mountDemo, type MountOptions } from '../ui/host.ts';
import type { Schema } from '../params/schema.ts';
import { writeUrlParams } from '../params/url.ts';
import { urlPrefix } from '../ui/links.ts';

const mounted = new Map<string, { demo: MountedDemo; container: HTMLElement; options: MountOptions; schema: Schema }>();
const waiting = new Map<string, ((demo: MountedDemo) => void)[]>();

export async function mountById(container: HTMLElement, id: string, options: MountOptions): Promise<MountedDemo> {
  const definition = await loadDemo(id);
  const demo = await mountDemo(container, definition, options);
  mounted.set(id, { demo, container, options, schema: definition.params });
  for (const resolve of waiting.get(id) ?? []) resolve(demo);
  waiting.delete(id);
  return demo;
}

/** The demo mounted under `id` now (a remount replaces it), if any. */
export function currentDemo(id: string): MountedDemo | null {
  return mounted.get(id)?.demo ?? null;
}

/** Resolves when the demo `id` has mounted (at once if it has). */
export function whenMounted(id: string): Promise<MountedDemo> {
  const now = currentDemo(id);
  if (now) return Promise.resolve(now);
  return new Promise((resolve) => waiting.set(id, [...(waiting.get(id) ?? []), resolve]));
}

/** Unmounts a demo and mounts it again where it was, in the same state. */
async function remount(id: string): Promise<void> {
  const entry = mounted.get(id);
  if (!entry) throw new RangeError(`remount: ${id} is not mounted`);
  const definition = await loadDemo(id);
  const params: Readonly<AnyParams> = entry.demo.params();
  entry.demo.unmount();
  const search = writeUrlParams(definition.params, params, new URLSearchParams(), urlPrefix(id, entry.options.mode));
  const demo = await mountDemo(entry.container, definition, { ...entry.options, search });
  mounted.set(id, { ...entry, demo });
}

declare global {
  interface Window {
    __quaternionExplainerDemos?: {
      ids(): string[];
      remount(id: string): Promise<void>;
      /** The parameter declarations of a mounted demo (plain data). */
      schema(id: string): Schema | undefined;
    };
  }
}
window.__quaternionExplainerDemos = { ids: () => [...mounted.keys()], remount, schema: (id) => mounted.get(id)?.schema };

export { loadAllDemos, isDemoId, DEMO_IDS } from '../demos/registry.ts';
