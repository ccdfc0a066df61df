// Pose maths of the page: the data gives each body's pose in ground (X_GB: a position and a unit
// quaternion (x, y, z, w)) and each shape's pose in its body (X_BS); the page draws the shape at
// X_GS = X_GB X_BS. Plain arrays, no three.js, so that node can test them.

/** q a p: the vector p rotated by the unit quaternion q = (x, y, z, w). */
export function rotate(q, p) {
    const [x, y, z, w] = q;
    // t = 2 (q_v x p); p' = p + w t + q_v x t
    const tx = 2 * (y * p[2] - z * p[1]);
    const ty = 2 * (z * p[0] - x * p[2]);
    const tz = 2 * (x * p[1] - y * p[0]);
    return [
        p[0] + w * tx + (y * tz - z * ty),
        p[1] + w * ty + (z * tx - x * tz),
        p[2] + w * tz + (x * ty - y * tx),
    ];
}

/** a b: the rotation b, then a (Hamilton product), quaternions (x, y, z, w). */
export function multiply(a, b) {
    const [ax, ay, az, aw] = a;
    const [bx, by, bz, bw] = b;
    return [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ];
}

/** X_AC = X_AB X_BC for poses {p, q}. */
export function compose(X_AB, X_BC) {
    const p = rotate(X_AB.q, X_BC.p);
    return { p: [X_AB.p[0] + p[0], X_AB.p[1] + p[1], X_AB.p[2] + p[2]], q: multiply(X_AB.q, X_BC.q) };
}

/** The point p_B of a body at pose X_GB, in G. */
export function transformPoint(X_GB, p_B) {
    const r = rotate(X_GB.q, p_B);
    return [X_GB.p[0] + r[0], X_GB.p[1] + r[1], X_GB.p[2] + r[2]];
}

/** Body `body`'s pose at `frame` from a run's flat bodyPoses (frames x bodies x 7). */
export function bodyPose(bodyPoses, bodies, frame, body) {
    const i = 7 * (frame * bodies + body);
    return {
        p: [bodyPoses[i], bodyPoses[i + 1], bodyPoses[i + 2]],
        q: [bodyPoses[i + 3], bodyPoses[i + 4], bodyPoses[i + 5], bodyPoses[i + 6]],
    };
}

/** The unit quaternion that turns the unit vector `from` onto the unit vector `to`. */
export function fromUnitVectors(from, to) {
    const d = from[0] * to[0] + from[1] * to[1] + from[2] * to[2];
    if (d < -1 + 1e-12) {
        // opposite: half a turn about any axis normal to `from`
        const axis = Math.abs(from[0]) > Math.abs(from[2]) ? [-from[1], from[0], 0] : [0, -from[2], from[1]];
        const n = Math.hypot(...axis);
        return [axis[0] / n, axis[1] / n, axis[2] / n, 0];
    }
    const c = [from[1] * to[2] - from[2] * to[1], from[2] * to[0] - from[0] * to[2], from[0] * to[1] - from[1] * to[0]];
    const q = [c[0], c[1], c[2], 1 + d];
    const n = Math.hypot(...q);
    return q.map((v) => v / n);
}

/**
 * The pose of a unit cylinder along y drawn from a to b: its centre, the rotation taking y onto
 * b - a, and its length |b - a|.
 */
export function segment(a, b) {
    const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const length = Math.hypot(...d);
    const q = length > 0 ? fromUnitVectors([0, 1, 0], d.map((v) => v / length)) : [0, 0, 0, 1];
    return { p: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2], q, length };
}

/** Point `k` of muscle `m` at `frame` from a run's flat musclePoints. */
export function musclePoint(musclePoints, totalPoints, offset, frame, k) {
    const i = 3 * (frame * totalPoints + offset + k);
    return [musclePoints[i], musclePoints[i + 1], musclePoints[i + 2]];
}

/** The point half way along the polyline `points` by length (a muscle's midpoint). */
export function midpoint(points) {
    let total = 0;
    for (let k = 1; k < points.length; ++k) total += Math.hypot(...points[k].map((v, i) => v - points[k - 1][i]));
    let left = total / 2;
    for (let k = 1; k < points.length; ++k) {
        const l = Math.hypot(...points[k].map((v, i) => v - points[k - 1][i]));
        if (l >= left && l > 0) return points[k - 1].map((v, i) => v + (left / l) * (points[k][i] - v));
        left -= l;
    }
    return points[points.length - 1].slice();
}
