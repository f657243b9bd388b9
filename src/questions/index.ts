// Every question of the article, by part. A question's id is stable (URLs, stored progress, messages to course pages
// use it); the instructors' page and the embed page read this list, as they read the demos' registry.
import { S1 } from './s1.ts';
import { S2 } from './s2.ts';
import { S3 } from './s3.ts';
import { S4 } from './s4.ts';
import { S5 } from './s5.ts';
import { S6 } from './s6.ts';
import { S7 } from './s7.ts';
import type { QuestionDef, SectionId } from './types.ts';

export const QUESTIONS_BY_SECTION: Readonly<Record<SectionId, readonly QuestionDef[]>> = { s1: S1, s2: S2, s3: S3, s4: S4, s5: S5, s6: S6, s7: S7 };

export const QUESTIONS: readonly QuestionDef[] = Object.values(QUESTIONS_BY_SECTION).flat();

export function findQuestion(id: string): QuestionDef | undefined {
  return QUESTIONS.find((q) => q.id === id);
}

export type * from './types.ts';
