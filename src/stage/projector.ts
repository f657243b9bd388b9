// Projector mode (projector=1, src/ui/display.ts sets the root's data-projector): for a room's back row, the views'
// arrows are thicker and their labels larger. Read when a view is built; the view host rebuilds the views when it
// changes, as it does for the colour scheme.
/** How much thicker an arrow is drawn. */
export const PROJECTOR_ARROW = 1.6;
/** How much larger a label's smallest size on screen is. */
export const PROJECTOR_LABEL = 1.5;

export function projectorOn(): boolean {
  return globalThis.document?.documentElement?.dataset.projector === 'on';
}
