// Pictures for `handexo snapshot` (params.js: capture=grid|sequence). Everything is rendered
// synchronously while the page loads: each view into the WebGL canvas, copied with its labels
// onto a 2D canvas, encoded as PNG. The report (images as data URLs, where each muscle's midpoint
// landed and whether it is seen, the scene's counts) is what `chromium --dump-dom` hands back.

import * as THREE from 'three';
import { colorBytes, fraction } from './colormaps.js';
import { drawColorBar, drawForceScale, drawFrameInfo, inkFor } from './overlay.js';
import { nearestFrame } from './params.js';
import { midpoint, musclePoint } from './pose.js';
import { quantityKey } from './scene.js';

const DEFAULT_SIZE = [1200, 800];

function frameInfo(data, r, frame, title) {
    const run = data.runs[r];
    const info = { title, time: run.time[frame], frame, frames: run.frames };
    if (run.motorAngleDeg && run.motorAngleDeg.length) {
        info.motorDeg = run.motorAngleDeg[frame];
        info.drivenDeg = run.drivenAngleDeg[frame];
        info.drivenName = run.drivenCoordinate;
        info.ringForceZ = run.ringForceZ[frame];
    }
    return info;
}

// where each muscle's midpoint is in the view (pixels from the top left) and whether it is seen
function probes(viewer, r, frame, x0, y0, w, h, settings) {
    const model = viewer.model, run = viewer.data.runs[r];
    const raycaster = new THREE.Raycaster();
    return model.muscles.map((m, i) => {
        const points = [];
        for (let k = 0; k < m.points; ++k) points.push(musclePoint(run.musclePoints, model.totalPoints, m.offset, frame, k));
        const p = new THREE.Vector3(...midpoint(points));
        const ndc = p.clone().project(viewer.camera);
        const dir = p.clone().sub(viewer.camera.position).normalize();
        raycaster.set(viewer.camera.position, dir);
        const hits = raycaster.intersectObjects(model.scene.children, true).filter((h) => h.object.visible);
        const visible = hits.length > 0 && hits[0].object.parent === m.group;
        const q = settings.quantity;
        const series = q === 'none' ? null : run[quantityKey(q)];
        const value = series && series.length ? series[i][frame] : null;
        const spec = viewer.quantity(q);
        return {
            muscle: m.name,
            frame,
            x: x0 + ((ndc.x + 1) / 2) * w,
            y: y0 + ((1 - ndc.y) / 2) * h,
            visible,
            value,
            expected: value === null || !spec ? null : colorBytes(settings.colormap, fraction(value, spec.min, spec.max)),
        };
    });
}

function canvas2d(w, h) {
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    return c;
}

/** runs x frames in one image (settings.runs rows; settings.times or settings.frames columns). */
export function captureGrid(viewer, settings) {
    const data = viewer.data;
    const [W, H] = settings.size || DEFAULT_SIZE;
    const rows = settings.runs.length ? settings.runs : [settings.run];
    for (const r of rows) if (!(r >= 0 && r < data.runs.length)) throw new Error(`run ${r}: the page has runs 0 to ${data.runs.length - 1}`);
    // each column a frame of each row's run: by time (the nearest frame) or by index
    const columns = settings.times.length ? settings.times.length : Math.max(1, settings.frames.length);
    const frameOf = (r, c) => {
        const run = data.runs[r];
        if (settings.times.length) return nearestFrame(run.time, settings.times[c]);
        const f = settings.frames.length ? settings.frames[c] : settings.frame !== undefined ? settings.frame : settings.time !== undefined ? nearestFrame(run.time, settings.time) : 0;
        if (!(Number.isInteger(f) && f >= 0 && f < run.frames)) throw new Error(`frame ${f}: run ${r} has frames 0 to ${run.frames - 1}`);
        return f;
    };
    const scale = Math.max(0.6, Math.min(2, H / 800));
    const withBar = settings.labels && settings.quantity !== 'none' && data.runs[0].activation.length > 0;
    const barW = withBar ? Math.round(120 * scale) : 0;
    const headerH = settings.labels && (columns > 1 || settings.titles.length) ? Math.round(30 * scale) : 0;
    const cw = Math.floor((W - barW) / columns), ch = Math.floor((H - headerH) / rows.length);
    const out = canvas2d(W, H);
    const ctx = out.getContext('2d');
    ctx.fillStyle = viewer.backgroundCss;
    ctx.fillRect(0, 0, W, H);
    const ink = inkFor(ctx, viewer.backgroundCss);
    let report = null;
    rows.forEach((r, i) => {
        for (let c = 0; c < columns; ++c) {
            const frame = frameOf(r, c), x = c * cw, y = headerH + i * ch;
            viewer.usePreset(settings.camera, cw / ch);
            ctx.drawImage(viewer.render(r, frame, cw, ch, settings.quantity, settings.colormap), x, y);
            if (!report) report = probes(viewer, r, frame, x, y, cw, ch, settings);
            if (settings.labels) drawFrameInfo(ctx, x + 10 * scale, y + 8 * scale, frameInfo(data, r, frame, c === 0 || rows.length > 1 ? data.runs[r].label : ''), scale, ink);
        }
    });
    if (headerH)
        for (let c = 0; c < columns; ++c) {
            ctx.font = `bold ${Math.round(16 * scale)}px "DejaVu Sans", Arial, sans-serif`;
            ctx.fillStyle = ink;
            ctx.textAlign = 'center';
            ctx.textBaseline = 'middle';
            const t = settings.titles[c] !== undefined ? settings.titles[c] : settings.times.length ? `t = ${settings.times[c]} s` : `frame ${settings.frames[c]}`;
            ctx.fillText(t, c * cw + cw / 2, headerH / 2);
        }
    if (withBar) {
        drawColorBar(ctx, W - barW + 10 * scale, headerH + 20 * scale, barW - 30 * scale, Math.min(H - headerH - 60 * scale, 420 * scale), viewer.quantity(settings.quantity), settings.colormap, scale, ink);
    }
    if (settings.labels && data.model.rings.length) drawForceScale(ctx, W - 10 * scale, H - 22 * scale, data.forceScale, scale, ink, 'right');
    return { images: [out.toDataURL('image/png')], probes: report, cells: { width: cw, height: ch, rows: rows.length, columns } };
}

/** One image a frame of one run (settings.frames; settings.runs[0] or settings.run). */
export function captureSequence(viewer, settings) {
    const r = settings.runs.length ? settings.runs[0] : settings.run;
    const run = viewer.data.runs[r];
    if (!run) throw new Error(`run ${r}: the page has runs 0 to ${viewer.data.runs.length - 1}`);
    const frames = settings.frames.length ? settings.frames : [0];
    const images = [];
    let report = null;
    for (const f of frames) {
        if (!(Number.isInteger(f) && f >= 0 && f < run.frames)) throw new Error(`frame ${f}: run ${r} has frames 0 to ${run.frames - 1}`);
        const one = captureGrid(viewer, { ...settings, runs: [r], times: [], frames: [f], titles: [] });
        images.push(one.images[0]);
        if (!report) report = one.probes;
    }
    return { images, probes: report };
}
