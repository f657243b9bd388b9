export const CHROMIUM_FLAGS: string[];
export function findChromium(options?: { full?: boolean }): { path: string; source: string; shell: boolean } | null;
