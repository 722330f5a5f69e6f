// tables/handshape-order.ts is written by scripts/handshape-order.ts from the ASL dictionary: it must
// still be what the script would write (a stale table only reorders the Worker's idle fitting, but a
// shape missing from it is fitted only when a sign first asks for it). Needs ../shared/data.
import { describe, expect, it } from 'vitest';
import { HANDSHAPE_ORDER } from '../../../tables/handshape-order.ts';
import { handshapeOrder, spmlSigns } from '../../../scripts/handshape-order.ts';
import { hasShared, readShared } from '../notation/shared-data.ts';

describe.skipIf(!hasShared('sgn4.spml'))('the idle-fitting order', () => {
  it('is the shapes and sides the dictionary uses, most signs first, as the script counts them', () => {
    const rows = handshapeOrder(spmlSigns(readShared('sgn4.spml')));
    expect(HANDSHAPE_ORDER.map(([base, side, n]) => ({ base, side, n }))).toEqual(rows);
  });
});
