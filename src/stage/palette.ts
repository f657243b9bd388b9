// Colours of the 3D views, one set per colour scheme. Each meets 3:1 contrast against its scheme's
// panel background (WCAG non-text contrast); no meaning is carried by colour alone (every axis and
// vector also has a letter).
export interface Palette {
  readonly background: string;
  readonly text: string;
  readonly x: string;
  readonly y: string;
  readonly z: string;
  /** The vector being rotated. */
  readonly input: string;
  /** The rotated vector. */
  readonly output: string;
  /** The rotation axis. */
  readonly axis: string;
  readonly neutral: string;
  readonly accent: string;
}

export const LIGHT: Palette = {
  background: '#ffffff',
  text: '#1d2127',
  x: '#c92a2a',
  y: '#2b7a3b',
  z: '#1c5fd4',
  input: '#6741d9',
  output: '#d9480f',
  axis: '#343a40',
  neutral: '#868e96',
  accent: '#0b7285',
};

export const DARK: Palette = {
  background: '#181b21',
  text: '#e9ecef',
  x: '#ff8787',
  y: '#69db7c',
  z: '#74a8ff',
  input: '#b197fc',
  output: '#ffa94d',
  axis: '#dee2e6',
  neutral: '#8d959e',
  accent: '#3bc9db',
};

/** The page's scheme: the one its address fixes (the root's data-theme, src/ui/display.ts), else the system's. */
export function currentScheme(): 'light' | 'dark' {
  const fixed = globalThis.document?.documentElement?.dataset.theme;
  if (fixed === 'light' || fixed === 'dark') return fixed;
  return typeof matchMedia === 'function' && matchMedia('(prefers-color-scheme: dark)').matches ? 'dark' : 'light';
}

export function currentPalette(): Palette {
  return currentScheme() === 'dark' ? DARK : LIGHT;
}
