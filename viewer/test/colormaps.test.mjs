// The colour maps byte for byte (node --test).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { COLORMAPS, colorBytes, colorOf, fraction, NO_VALUE } from '../page/colormaps.js';
import { VIRIDIS } from '../page/viridis.js';

test('classic is OpenSim computePathColor: (a, 0, 1 - a) in sRGB bytes', () => {
    assert.deepEqual(colorBytes('classic', 0.3), [77, 0, 179]);
    assert.deepEqual(colorBytes('classic', 0), [0, 0, 255]);
    assert.deepEqual(colorBytes('classic', 1), [255, 0, 0]);
    assert.deepEqual(colorBytes('classic', 0.5), [128, 0, 128]);
    for (let k = 0; k <= 100; ++k) {
        const a = k / 100;
        assert.deepEqual(colorBytes('classic', a), [Math.round(255 * a), 0, Math.round(255 * (1 - a))]);
    }
});

test('classic clamps activations outside [0, 1]', () => {
    assert.deepEqual(colorBytes('classic', -0.2), [0, 0, 255]);
    assert.deepEqual(colorBytes('classic', 1.7), [255, 0, 0]);
});

test('modern is the OpenSim GUI map: 0.1 classic + 0.9 (0.13 + 0.32a, 0.16 - 0.11a, 0.89 - 0.84a)', () => {
    // a = 0: 0.9 * (0.13, 0.16, 0.89) + 0.1 * (0, 0, 1) = (0.117, 0.144, 0.901)
    assert.deepEqual(colorBytes('modern', 0), [30, 37, 230]);
    // a = 1: 0.9 * (0.45, 0.05, 0.05) + 0.1 * (1, 0, 0) = (0.505, 0.045, 0.045)
    assert.deepEqual(colorBytes('modern', 1), [129, 11, 11]);
    // a = 0.3: 0.9 * (0.226, 0.127, 0.638) + 0.1 * (0.3, 0, 0.7) = (0.2334, 0.1143, 0.6442)
    assert.deepEqual(colorBytes('modern', 0.3), [60, 29, 164]);
});

test('viridis is matplotlib\'s table, entry floor(256 a)', () => {
    assert.equal(VIRIDIS.length, 256);
    assert.deepEqual(colorBytes('viridis', 0), [0x44, 0x01, 0x54]); // #440154
    assert.deepEqual(colorBytes('viridis', 0.5), [0x21, 0x91, 0x8c]); // #21918c
    assert.deepEqual(colorBytes('viridis', 1), [0xfd, 0xe7, 0x25]); // #fde725
    assert.deepEqual(colorBytes('viridis', 0.25), VIRIDIS[64]);
    assert.deepEqual(colorBytes('viridis', 0.2499), VIRIDIS[63]);
});

test('no value (NaN, null) is grey; an unknown map is an error', () => {
    for (const m of COLORMAPS) assert.deepEqual(colorOf(m, NaN), NO_VALUE);
    assert.deepEqual(colorOf('classic', null), NO_VALUE);
    assert.throws(() => colorOf('jet', 0.5), /unknown colour map 'jet'/);
});

test('a quantity maps onto [0, 1] between its colour bar ends', () => {
    assert.equal(fraction(30, 0, 60), 0.5);
    assert.equal(fraction(90, 0, 60), 1);
    assert.equal(fraction(-1, 0, 60), 0);
    assert.ok(Number.isNaN(fraction(null, 0, 1)));
});
