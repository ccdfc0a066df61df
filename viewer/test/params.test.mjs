// URL parameters (node --test).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { nearestFrame, parseParams, selectedFrame } from '../page/params.js';

test('defaults', () => {
    const s = parseParams('', '');
    assert.equal(s.camera, 'fig2b');
    assert.equal(s.colormap, 'classic');
    assert.equal(s.quantity, 'activation');
    assert.equal(s.controls, true);
    assert.equal(s.capture, null);
    assert.equal(s.size, null);
});

test('query and hash both count; the hash wins', () => {
    const s = parseParams('?camera=top&frame=3', '#camera=fig12&size=640x480&controls=0&background=%23102030');
    assert.equal(s.camera, 'fig12');
    assert.equal(s.frame, 3);
    assert.deepEqual(s.size, [640, 480]);
    assert.equal(s.controls, false);
    assert.equal(s.plot, false); // no controls, no plot
    assert.equal(s.background, '#102030');
});

test('frames as a list or FIRST:LAST:STEP; titles split on |', () => {
    assert.deepEqual(parseParams('?frames=0,750').frames, [0, 750]);
    assert.deepEqual(parseParams('?frames=0:20:10').frames, [0, 10, 20]);
    assert.deepEqual(parseParams('?titles=closing, t=0.4|opening').titles, ['closing, t=0.4', 'opening']);
});

test('bad values are errors that name them', () => {
    assert.throws(() => parseParams('?camera=front'), /camera 'front': one of fig2b, fig12, top, side/);
    assert.throws(() => parseParams('?size=12x'), /size '12x'/);
    assert.throws(() => parseParams('?time=soon'), /time: 'soon' is not a number/);
    assert.throws(() => parseParams('?colormap=jet'), /colormap 'jet'/);
});

test('a time selects the nearest frame; a frame is checked', () => {
    const t = [0, 0.001, 0.002, 0.003];
    assert.equal(nearestFrame(t, 0.0014), 1);
    assert.equal(nearestFrame(t, 0.0016), 2);
    assert.equal(nearestFrame(t, -5), 0);
    assert.equal(nearestFrame(t, 5), 3);
    assert.equal(selectedFrame(t, { time: 0.0021 }), 2);
    assert.equal(selectedFrame(t, { frame: 3 }), 3);
    assert.throws(() => selectedFrame(t, { frame: 4 }), /frames 0 to 3/);
});
