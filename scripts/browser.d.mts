export const CHROMIUM_FLAGS: string[];
export function findChromium(options?: { full?: boolean }): { path: string; source: string; shell: boolean } | null;
export const ENGINE_PACKAGES: Record<keyof Engines, string>;
export interface Engines {
  firefox: string | null;
  webkitDriver: string | null;
  miniBrowser: string | null;
  xvfb: string | null;
}
export function findEngines(): Engines;
