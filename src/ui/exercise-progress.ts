// Which chapter exercises a student has solved, remembered in localStorage (through storage.ts: a
// blocked or full storage keeps it for the session and never throws). The check view marks an
// exercise solved; the chapter view shows it. A solved exercise stays solved: nothing unmarks it.
import { safeStorageGet, safeStorageSet } from './storage';

const PREFIX = 'qlab.exercise.';

export function isExerciseSolved(id: string): boolean {
  return safeStorageGet(PREFIX + id) === 'solved';
}

export function markExerciseSolved(id: string): void {
  if (!isExerciseSolved(id)) safeStorageSet(PREFIX + id, 'solved');
}
