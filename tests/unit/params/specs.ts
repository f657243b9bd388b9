// One parameter of every kind, the schema that the schema and URL tests share.
import { param } from '../../../src/params/schema.ts';

export const angle = param.angle({ name: 'angle', label: 'Angle', default: 90, min: -360, max: 360, step: 1 });
export const axis = param.axis({ name: 'axis', label: 'Axis', default: [1, 0, 0] });
export const vector = param.vector({ name: 'v', label: 'Vector', default: [0, 1, 0], min: -2, max: 2, step: 0.05 });
export const quaternion = param.quaternion({ name: 'q', label: 'Q', default: [1, 0, 0, 0], min: -10, max: 10, step: 0.01 });
export const choice = param.choice({
  name: 'operator',
  label: 'Operator',
  default: 'qvq*',
  options: [
    { value: 'qvq*', label: 'Q v Q*' },
    { value: 'q*vq', label: 'Q* v Q' },
  ],
});
export const toggle = param.toggle({ name: 'k', label: 'Fourth unit', default: false });
const number = param.number({ name: 't', label: 't', default: 0.5, min: 0, max: 1, step: 0.01 });
export const schema = [angle, axis, vector, quaternion, choice, toggle, number] as const;
