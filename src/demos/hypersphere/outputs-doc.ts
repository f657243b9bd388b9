// What each field of hypersphere's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page loads
// it, so the words weigh nothing in the demos' chunks. The projection is stereographic, from −1.
import type { HypersphereOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof HypersphereOutputs, string>> = {
  q: 'q = cos(θ/2) + û sin(θ/2), scalar first.',
  unitAxis: 'The axis û, normalised.',
  image: 'Where the projection puts q: (q₁, q₂, q₃)/(1 + q₀) = û tan(θ/4); null when 1 + q₀ ≤ 1e-12 (q = −1, at θ = 360°: at infinity).',
  atInfinity: 'true when image is null.',
  along: 'The signed distance of image along û: tan(θ/4), negative past 360° (the point comes back from the −û side); null with image.',
  distance: '|image| = |tan(θ/4)|, the distance from the centre, where 1 sits; null with image.',
  minusImage: 'Where the projection puts −q, the same rotation; null when −q is within 1e-12 of −1 (q = 1, at θ = 0° or 720°).',
  minusDistance: '|minusImage| = 1/distance, up to rounding; null with minusImage.',
  circlePoint: 'q’s point on the unit circle of the one-dimension-lower picture: (sin(θ/2), cos(θ/2)), its û part and its real part.',
  turns: 'θ/360: how many turns the rotation makes.',
};
