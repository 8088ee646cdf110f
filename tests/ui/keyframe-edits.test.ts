// The keyframe editor's buttons as pure list edits: add after, remove (never below two), move.
import { describe, expect, it } from 'vitest';
import { MAX_KEYS, keyframeEdits } from '../../src/ui/views/keyframe-editor';

const key = (alpha: number, beta = 0, gamma = 0) => ({ alpha, beta, gamma });

describe('keyframeEdits', () => {
  it('adds halfway to the next keyframe, or a copy after the last; not beyond the maximum', () => {
    expect(keyframeEdits.add([key(0), key(90, 10, -20)], 0)).toEqual([
      key(0),
      key(45, 5, -10),
      key(90, 10, -20),
    ]);
    expect(keyframeEdits.add([key(0), key(90)], 1)).toEqual([key(0), key(90), key(90)]);
    expect(
      keyframeEdits.add(
        Array.from({ length: MAX_KEYS }, (_, i) => key(i)),
        0,
      ),
    ).toBeNull();
  });

  it('removes one, but never below two', () => {
    expect(keyframeEdits.remove([key(1), key(2), key(3)], 1)).toEqual([key(1), key(3)]);
    expect(keyframeEdits.remove([key(1), key(2)], 0)).toBeNull();
  });

  it('moves one up or down by swapping with its neighbour; not past the ends', () => {
    expect(keyframeEdits.move([key(1), key(2), key(3)], 2, -1)).toEqual([key(1), key(3), key(2)]);
    expect(keyframeEdits.move([key(1), key(2), key(3)], 0, 1)).toEqual([key(2), key(1), key(3)]);
    expect(keyframeEdits.move([key(1), key(2)], 0, -1)).toBeNull();
    expect(keyframeEdits.move([key(1), key(2)], 1, 1)).toBeNull();
  });
});
