// What each field of double-cover's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks.
import type { DoubleCoverOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof DoubleCoverOutputs, string>> = {
  q: 'q = cos(θ/2) + û sin(θ/2) for the turn θ, scalar first, with the parts that are 0 in exact arithmetic set to 0: q = 1 or −1 at a whole number of turns, real part 0 at an odd number of half-turns.',
  minusQ: '−q, scalar first.',
  used: 'The quaternion that turns the object: q, or −q with negate on.',
  matrix: 'The rotation matrix of used, row by row.',
  signDifference: 'The largest entry of |R(q) − R(−q)|, the two rotation matrices: always 0, since q and −q turn alike.',
  unitAxis: 'The axis û, normalised.',
  start: 'Where the object’s pointer p starts: a unit vector at right angles to û, the basis vector least along û (less its û part) turned 30° about û.',
  side: 'Where the object’s side arrow s starts: û × start.',
  w: 'The pointer now: start turned by used.',
  flag: 'The side arrow now: side turned by used.',
  back: 'true when the object is back where it started: θ is a whole number of turns (decided on θ as set, not on the rounded matrix).',
  qAngle: 'The angle of q on its circle, θ/2, in degrees.',
  turns: 'How many turns the object has made: θ/360.',
  qTurns: 'How many times q has gone round its circle: θ/720.',
};
