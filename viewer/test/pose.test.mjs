// The page's pose maths against closed forms and against a rotation matrix (node --test).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { bodyPose, compose, fromUnitVectors, midpoint, multiply, rotate, segment, transformPoint } from '../page/pose.js';

const close = (a, b, tol = 1e-12) => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${a} != ${b}`));

// the unit quaternion (x, y, z, w) of a turn by `angle` about the unit `axis`
const about = (axis, angle) => [...axis.map((v) => v * Math.sin(angle / 2)), Math.cos(angle / 2)];

// the rotation matrix of q, written out (the textbook formula), rows
function matrix([x, y, z, w]) {
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ];
}
const times = (R, p) => R.map((row) => row[0] * p[0] + row[1] * p[1] + row[2] * p[2]);

test('a quarter turn about z takes x to y, y to -x', () => {
    const q = about([0, 0, 1], Math.PI / 2);
    close(rotate(q, [1, 0, 0]), [0, 1, 0]);
    close(rotate(q, [0, 1, 0]), [-1, 0, 0]);
    close(rotate(q, [0, 0, 1]), [0, 0, 1]);
});

test('rotate agrees with the rotation matrix for any unit quaternion', () => {
    let seed = 7;
    const rand = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let k = 0; k < 100; ++k) {
        const q = [rand(), rand(), rand(), rand()];
        const n = Math.hypot(...q);
        const u = q.map((v) => v / n);
        const p = [rand(), rand(), rand()];
        close(rotate(u, p), times(matrix(u), p), 1e-14);
    }
});

test('multiply composes rotations: (a b) p = a (b p)', () => {
    const a = about([0, 0, 1], 0.7), b = about([0.6, 0, 0.8], -1.3);
    const p = [0.01, -0.02, 0.03];
    close(rotate(multiply(a, b), p), rotate(a, rotate(b, p)), 1e-15);
});

test('X_GS = X_GB X_BS places a shape point where the body puts it', () => {
    const X_GB = { p: [0.1, 0.2, 0.3], q: about([1, 0, 0], Math.PI / 2) };
    const X_BS = { p: [0, 0.01, 0], q: about([0, 1, 0], Math.PI / 2) };
    const X_GS = compose(X_GB, X_BS);
    // S's origin: B's origin + R_GB (0, 0.01, 0) = (0.1, 0.2, 0.31)
    close(X_GS.p, [0.1, 0.2, 0.31], 1e-15);
    // a point of S: the same as through B
    const p_S = [0.002, -0.003, 0.004];
    close(transformPoint(X_GS, p_S), transformPoint(X_GB, transformPoint(X_BS, p_S)), 1e-15);
});

test('bodyPose reads the flat frames x bodies x 7 layout', () => {
    const poses = [];
    for (let f = 0; f < 2; ++f) for (let b = 0; b < 3; ++b) poses.push(f, b, 0, 0, 0, 0, 1);
    const X = bodyPose(poses, 3, 1, 2);
    assert.deepEqual(X.p, [1, 2, 0]);
    assert.deepEqual(X.q, [0, 0, 0, 1]);
});

test('a segment puts the unit y cylinder between its ends', () => {
    const a = [0.01, 0.02, -0.03], b = [0.04, -0.02, 0.05];
    const s = segment(a, b);
    close(s.p, [0.025, 0, 0.01], 1e-15);
    assert.ok(Math.abs(s.length - Math.hypot(0.03, -0.04, 0.08)) < 1e-15);
    // the cylinder's ends (0, +-1/2, 0) scaled by its length land on a and b
    close(transformPoint({ p: s.p, q: s.q }, [0, s.length / 2, 0]), b, 1e-15);
    close(transformPoint({ p: s.p, q: s.q }, [0, -s.length / 2, 0]), a, 1e-15);
    // and so do opposite and equal directions
    close(rotate(fromUnitVectors([0, 1, 0], [0, -1, 0]), [0, 1, 0]), [0, -1, 0], 1e-15);
    close(rotate(fromUnitVectors([0, 1, 0], [0, 1, 0]), [0, 1, 0]), [0, 1, 0], 1e-15);
});

test('the midpoint of a polyline is half way along it', () => {
    close(midpoint([[0, 0, 0], [1, 0, 0], [1, 3, 0]]), [1, 1, 0]);
    close(midpoint([[0, 0, 0], [2, 0, 0]]), [1, 0, 0]);
});
