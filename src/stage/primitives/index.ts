// Reusable visual pieces of the 3D views, one file each: a labelled arrow, a plain rod, a rotation axis, lettered
// axes, the unit sphere, a circle, an angle arc, the rotation-plane disc, a fading trail, a thin polyline, a point
// marker and text labels (whose layout on screen is label-layout.ts). Each piece creates its resources through
// `track`, so the demo's tracker disposes them on unmount. Arrows, rods and markers are unlit (flat colours), which
// keeps them crisp and lets tests read their exact colour. The aircraft (aircraft.ts) is imported on its own.
export { AngleArc } from './angle-arc.ts';
export { Arrow, type ArrowOptions } from './arrow.ts';
export { axes, flatAxes } from './axes.ts';
export { circle } from './circle.ts';
export { keepReadable, MIN_LABEL_CSS_PX, setLabelAnchor } from './label-layout.ts';
export { marker } from './marker.ts';
export { Polyline, type PolylineOptions } from './polyline.ts';
export { coneGeometry, Rod, type RodOptions } from './rod.ts';
export { RotationAxis, type RotationAxisOptions } from './rotation-axis.ts';
export { RotationPlaneDisc } from './rotation-plane-disc.ts';
export { textLabel } from './text-label.ts';
export { Trail } from './trail.ts';
export type { Track } from './track.ts';
export { unitSphere } from './unit-sphere.ts';
