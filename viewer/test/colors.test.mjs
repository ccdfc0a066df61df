// three.js colour management as the page uses it (node --test): a colour map's sRGB value given
// with SRGBColorSpace is stored linear and comes back to the same sRGB bytes, so the screen shows
// the map's bytes; given without it, three takes the value as linear and shows other bytes
// (pitfalls.md: classic at 0.3 as (149, 0, 218) instead of (77, 0, 179)).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { Color, SRGBColorSpace } from 'three';
import { COLORMAPS, colorBytes, colorOf } from '../page/colormaps.js';

const bytes = (c) => {
    const out = {};
    c.getRGB(out, SRGBColorSpace);
    return [out.r, out.g, out.b].map((v) => Math.round(255 * v));
};

test('an sRGB colour set as sRGB comes back as the same bytes', () => {
    for (const map of COLORMAPS)
        for (let k = 0; k <= 20; ++k) {
            const a = k / 20;
            const rgb = colorOf(map, a);
            const got = bytes(new Color().setRGB(...rgb, SRGBColorSpace));
            const want = colorBytes(map, a);
            // exactly equal, but where 255 c is a half (0.1 -> 25.5): the round trip's last bit
            // decides, as the GPU's rounding would
            got.forEach((g, i) => {
                const half = Math.abs(((255 * rgb[i]) % 1) - 0.5) < 1e-9;
                assert.ok(g === want[i] || (half && Math.abs(g - want[i]) === 1), `${map} at ${a}: ${got} != ${want}`);
            });
        }
    // stored linear: the working value of 0.3 is about 0.073
    const c = new Color().setRGB(0.3, 0, 0.7, SRGBColorSpace);
    assert.ok(Math.abs(c.r - 0.0732) < 1e-3);
});

test('the same numbers given as linear would show other bytes', () => {
    assert.deepEqual(bytes(new Color(0.3, 0, 0.7)), [149, 0, 218]);
});
