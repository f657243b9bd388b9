export const MANIFEST: string;
export const LAUNCH: string;
export const PACKAGE: string;
export function pageTitle(html: string): string;
export function manifest(p: { title: string; version: string; launch: string; files: readonly string[] }): string;
export function buildPackage(p: { single: string; outDir: string; version: string }): { path: string; title: string; manifest: string; bytes: number };
