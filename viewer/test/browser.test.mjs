// The viewer in a real browser: headless Chromium opens handexo's page from file:// with WebGL
// (SwiftShader) through `handexo snapshot`, on the passive study's run. Run by ctest as
//   node browser.test.mjs   with HANDEXO_EXE, HANDEXO_MODELS_DIR and HANDEXO_TEST_DIR set.
// Without Chromium it prints why and exits 77, which ctest reports as skipped.
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { before, test } from 'node:test';
import { colorBytes } from '../page/colormaps.js';
import { readPng } from './png.mjs';

const exe = process.env.HANDEXO_EXE, models = process.env.HANDEXO_MODELS_DIR, dir = process.env.HANDEXO_TEST_DIR;
if (!exe || !models || !dir) {
    console.error('set HANDEXO_EXE, HANDEXO_MODELS_DIR and HANDEXO_TEST_DIR');
    process.exit(2);
}
const chromium = ['chromium', 'chromium-browser', 'google-chrome'].find((c) => spawnSync('which', [c]).status === 0);
if (!process.env.HANDEXO_CHROMIUM && !chromium) {
    console.log('# SKIP: headless Chromium is not installed (apt-get install chromium); the viewer is not tested in a browser');
    process.exit(77);
}

const handexo = (...args) => execFileSync(exe, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const run = join(dir, 'passive'), view = ['--camera', 'side', '--size', '900x600'];
let sequence, single, model;

function readCsv(path) {
    const [head, ...rows] = readFileSync(path, 'utf8').trim().split('\n');
    const names = head.split(',');
    const columns = Object.fromEntries(names.map((n) => [n, []]));
    for (const r of rows) r.split(',').forEach((v, i) => columns[names[i]].push(Number(v)));
    return columns;
}

before(() => {
    rmSync(dir, { recursive: true, force: true });
    mkdirSync(dir, { recursive: true });
    handexo('run', join(models, 'studies/paper_passive.xml'), '--out', run, '--quiet');
    // one Chromium: frames 0 and 750 of a sequence; another: frame 750 alone
    handexo('snapshot', run, '--frames', '0:750:750', '--out', join(dir, 'seq'), '--report', join(dir, 'seq.json'), ...view, '--quiet');
    handexo('snapshot', run, '--frame', '750', '--out', join(dir, 'f750.png'), '--report', join(dir, 'f750.json'), ...view, '--quiet');
    sequence = JSON.parse(readFileSync(join(dir, 'seq.json'), 'utf8'));
    single = JSON.parse(readFileSync(join(dir, 'f750.json'), 'utf8'));
    model = JSON.parse(handexo('validate', join(models, 'hand_exo.xml'), '--json'));
});

test('the page loads from file:// and draws with WebGL', () => {
    assert.match(single.webgl.version, /WebGL/);
    assert.ok(single.webgl.renderer.length > 0);
    assert.ok(existsSync(join(dir, 'seq/frame_00000.png')) && existsSync(join(dir, 'seq/frame_00750.png')));
    console.log(`# WebGL: ${single.webgl.version}, ${single.webgl.renderer}; page loaded in ${single.timing.loadMs.toFixed(0)} ms`);
});

test('the scene holds what the model holds', () => {
    const c = single.counts;
    assert.equal(c.bodies, model.bodies.length);
    assert.equal(c.muscles, model.muscles.length);
    // a tube of segments between the points drawn of each muscle, as the run's model file has
    // them: its path points, and for each of its wraps two tangent points and 24 surface points
    // (viewer/src/DrawnPath.h)
    const xml = readFileSync(join(run, 'model.xml'), 'utf8');
    const points = (xml.match(/<(PathPoint|ConditionalPathPoint|MovingPathPoint) /g) || []).length;
    const wraps = (xml.match(/<PathWrap /g) || []).length;
    assert.equal(c.muscleSegments, points + 26 * wraps - model.muscles.length);
    assert.equal(c.rings, model.forces.filter((f) => f.type === 'RingBushing').length);
});

test("a muscle's midpoint shows the colour map's colour for that frame's activation", () => {
    const series = readCsv(join(run, 'timeseries.csv'));
    const png = readPng(readFileSync(join(dir, 'f750.png')));
    const seen = single.probes.filter((p) => p.visible);
    assert.ok(seen.length >= 2, `only ${seen.length} muscle midpoints are in view`);
    for (const p of seen) {
        const a = series[`activation_${p.muscle}`][750];
        // OpenSim's classic map in sRGB bytes, written out here
        const expected = [Math.round(255 * Math.min(1, Math.max(0, a))), 0, Math.round(255 * (1 - Math.min(1, Math.max(0, a))))];
        assert.deepEqual(colorBytes('classic', a), expected);
        const got = png.pixel(Math.round(p.x), Math.round(p.y));
        got.forEach((v, i) => assert.ok(Math.abs(v - expected[i]) <= 2, `${p.muscle} at (${p.x.toFixed(1)}, ${p.y.toFixed(1)}): ${got} for a = ${a.toFixed(4)}, expected ${expected}`));
    }
});

test('frames 0 and 750 differ', () => {
    const a = readPng(readFileSync(join(dir, 'seq/frame_00000.png'))), b = readPng(readFileSync(join(dir, 'seq/frame_00750.png')));
    let differing = 0;
    for (let y = 0; y < a.height; ++y)
        for (let x = 0; x < a.width; ++x) if (a.pixel(x, y).some((v, i) => v !== b.pixel(x, y)[i])) ++differing;
    assert.ok(differing > 1000, `${differing} pixels differ`);
});

test('a frame sequence is also an MP4 where ffmpeg is installed', (t) => {
    if (spawnSync('which', ['ffmpeg']).status !== 0) return t.skip('ffmpeg is not installed');
    const mp4 = readFileSync(join(dir, 'seq/frames.mp4'));
    assert.equal(mp4.toString('latin1', 4, 8), 'ftyp');
});

test('two snapshots of one frame are byte-identical', () => {
    assert.ok(readFileSync(join(dir, 'f750.png')).equals(readFileSync(join(dir, 'seq/frame_00750.png'))));
});
