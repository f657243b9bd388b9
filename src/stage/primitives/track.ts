// What every primitive is given: the view's `track`, which registers a geometry, material or texture
// with the demo's ResourceTracker (and returns it), so that unmounting disposes it.
export type Track = <T>(resource: T) => T;
