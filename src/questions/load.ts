// Each section's questions loaded with that part of the article (never before its text): the article's question
// blocks name their section, and vite.config.ts puts a part's sections in one chunk, as it does the part's demos. The embed and instructors' pages, which need them all, read index.ts.
import type { QuestionDef, SectionId } from './types.ts';

export const loadSection: Readonly<Record<SectionId, () => Promise<readonly QuestionDef[]>>> = {
  s1: () => import('./s1.ts').then((m) => m.S1),
  s2: () => import('./s2.ts').then((m) => m.S2),
  s3: () => import('./s3.ts').then((m) => m.S3),
  s4: () => import('./s4.ts').then((m) => m.S4),
  s5: () => import('./s5.ts').then((m) => m.S5),
  s6: () => import('./s6.ts').then((m) => m.S6),
  s7: () => import('./s7.ts').then((m) => m.S7),
};
