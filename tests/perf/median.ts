// The benches' one summary of repeated measurements: the median (of an even count, the upper of
// the two middle values), which one slow run on a loaded machine does not move.

export const median = (values: readonly number[]): number =>
  [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;
