// Responsibility: argument validation and the wording of every error the math module throws.

/** Renders a value for an error message: arrays as [a,b,c], strings quoted, others via String(). */
export function fmt(value: unknown): string {
  if (Array.isArray(value) || ArrayBuffer.isView(value)) {
    const items = Array.from(value as ArrayLike<unknown>, (x) => (typeof x === 'number' ? String(x) : fmt(x)));
    return `[${items.join(',')}]`;
  }
  if (typeof value === 'string') return JSON.stringify(value);
  if (typeof value === 'object' && value !== null) {
    try {
      return JSON.stringify(value);
    } catch {
      return Object.prototype.toString.call(value);
    }
  }
  return String(value);
}

function isNumericArrayLike(v: unknown): v is ArrayLike<unknown> {
  return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
}

/** Throws TypeError unless x is a number, RangeError unless it is finite. */
export function requireFinite(fn: string, name: string, x: unknown): asserts x is number {
  if (typeof x !== 'number') {
    throw new TypeError(`${fn}: ${name} must be a finite number, got ${fmt(x)} (${typeof x})`);
  }
  if (!Number.isFinite(x)) throw new RangeError(`${fn}: ${name} must be a finite number, got ${fmt(x)}`);
}

/** Throws TypeError unless v is an array/typed array of n numbers, RangeError if a component is not finite. */
export function requireArray(fn: string, name: string, v: unknown, n: number): void {
  if (!isNumericArrayLike(v) || v.length !== n) {
    throw new TypeError(`${fn}: ${name} must be an array of ${n} numbers, got ${fmt(v)}`);
  }
  for (let i = 0; i < n; i++) {
    const x = v[i];
    if (typeof x !== 'number') {
      throw new TypeError(`${fn}: ${name} must be an array of ${n} numbers, got ${fmt(v)}`);
    }
    if (!Number.isFinite(x)) {
      throw new RangeError(`${fn}: ${name} must have finite components, got ${fmt(v)}`);
    }
  }
}

/** Throws TypeError unless out is undefined or a writable numeric array of at least n slots. */
export function requireOut(fn: string, out: unknown, n: number): void {
  if (out === undefined) return;
  if (!isNumericArrayLike(out) || (ArrayBuffer.isView(out) && out.length < n)) {
    throw new TypeError(`${fn}: out must be a number[] or Float32Array/Float64Array of length ${n}, got ${fmt(out)}`);
  }
}

/**
 * Cold path of the fast functions, called only after their cheap result check failed. `specs` is a flat list of
 * (name, value, length) triples, length 0 meaning a number. Throws for the first bad argument, or reports an
 * overflow if every argument was fine. Flat arguments keep the callers' bytecode small enough to be inlined.
 */
export function invalid(fn: string, ...specs: unknown[]): never {
  const shown: string[] = [];
  for (let i = 0; i + 2 < specs.length; i += 3) {
    const name = specs[i] as string, value = specs[i + 1], n = specs[i + 2] as number;
    if (n === 0) requireFinite(fn, name, value);
    else requireArray(fn, name, value, n);
    shown.push(`${name} = ${fmt(value)}`);
  }
  throw new RangeError(`${fn}: result is not finite (overflow) for ${shown.join(', ')}`);
}

/**
 * True when all four numbers are finite (NaN and ±Infinity fail). The fast functions call it on every result, so it
 * tests the sum first: in the common case that is three additions and one test, where testing each number is four
 * tests and four branches. A NaN or infinite number makes the sum non-finite, but so can finite numbers whose sum
 * overflows (1e308 + 1e308): a non-finite sum is only the reason to test each number.
 */
export function finite4(a: number, b: number, c: number, d: number): boolean {
  if (Number.isFinite(a + b + c + d)) return true;
  return Number.isFinite(a) && Number.isFinite(b) && Number.isFinite(c) && Number.isFinite(d);
}

/** True when all three numbers are finite: the sum first, as in finite4, then each one only if the sum is not. */
export function finite3(a: number, b: number, c: number): boolean {
  if (Number.isFinite(a + b + c)) return true;
  return Number.isFinite(a) && Number.isFinite(b) && Number.isFinite(c);
}
