// What the page writes over the 3D view, on a 2D canvas: the time and frame, the motor and
// finger angles, the run's label, the colour bar of the muscle quantity and the scale of the ring
// force arrows. The same drawing serves the live page and the pictures.

import { colorOf } from './colormaps.js';

const FONT = '"DejaVu Sans", Arial, sans-serif';

function text(ctx, s, x, y, size, color = '#222', align = 'left', weight = '') {
    ctx.font = `${weight} ${size}px ${FONT}`;
    ctx.fillStyle = color;
    ctx.textAlign = align;
    ctx.textBaseline = 'top';
    ctx.fillText(s, x, y);
}

export function fmt(v, digits) {
    return v === undefined || v === null || Number.isNaN(v) ? '-' : v.toFixed(digits);
}

/** The frame's time and angles at the view's top left (x, y); `scale` sizes the text. */
export function drawFrameInfo(ctx, x, y, info, scale = 1, color = '#222') {
    const s = Math.round(14 * scale);
    let line = y;
    if (info.title) {
        text(ctx, info.title, x, line, Math.round(16 * scale), color, 'left', 'bold');
        line += 1.5 * s;
    }
    text(ctx, `t = ${fmt(info.time, 3)} s   frame ${info.frame} / ${info.frames - 1}`, x, line, s, color);
    line += 1.35 * s;
    if (info.motorDeg !== undefined) {
        text(ctx, `motor ${fmt(info.motorDeg, 2)} deg   ${info.drivenName} ${fmt(info.drivenDeg, 2)} deg`, x, line, s, color);
        line += 1.35 * s;
    }
    if (info.ringForceZ !== undefined) text(ctx, `ring force z ${fmt(info.ringForceZ, 3)} N`, x, line, s, color);
}

/** A vertical colour bar in the box (x, y, w, h): the bar, its ends' values, the quantity. */
export function drawColorBar(ctx, x, y, w, h, quantity, colormap, scale = 1, color = '#222') {
    const s = Math.round(13 * scale);
    const barW = Math.round(18 * scale), top = y + 2 * s, bottom = y + h - 1.5 * s;
    text(ctx, quantity.label + (quantity.unit ? ` (${quantity.unit})` : ''), x + w, y, s, color, 'right');
    for (let py = Math.floor(top); py < bottom; ++py) {
        const a = 1 - (py - top) / (bottom - top);
        const [r, g, b] = colorOf(colormap, a).map((c) => Math.round(255 * c));
        ctx.fillStyle = `rgb(${r},${g},${b})`;
        ctx.fillRect(x + w - barW, py, barW, 1);
    }
    ctx.strokeStyle = color;
    ctx.lineWidth = 1;
    ctx.strokeRect(x + w - barW + 0.5, Math.floor(top) + 0.5, barW - 1, Math.ceil(bottom - top) - 1);
    // ticks at a round step, about five of them
    const span = quantity.max - quantity.min;
    const step = niceStep(span / 5);
    const digits = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
    for (let v = Math.ceil(quantity.min / step - 1e-9) * step; v <= quantity.max + 1e-9 * span; v += step) {
        const py = bottom - ((bottom - top) * (v - quantity.min)) / span;
        text(ctx, v.toFixed(digits), x + w - barW - 4 * scale, py - s / 2, s, color, 'right');
    }
}

/** The smallest of 1, 2, 5 x 10^k at least `x` (> 0). */
export function niceStep(x) {
    const decade = Math.pow(10, Math.floor(Math.log10(x)));
    for (const m of [1, 2, 5, 10]) if (m * decade >= x * (1 - 1e-9)) return m * decade;
    return 10 * decade;
}

/** The arrows' scale ("arrows: 10 mm = 0.5 N") at (x, y). */
export function drawForceScale(ctx, x, y, forceScale, scale = 1, color = '#222', align = 'left') {
    const newtons = 0.01 / forceScale;
    text(ctx, `ring force arrows: 10 mm = ${+newtons.toPrecision(3)} N`, x, y, Math.round(12 * scale), color, align);
}

/** A readable text colour over `background` (a CSS colour the canvas understands). */
export function inkFor(ctx, background) {
    ctx.fillStyle = background;
    const c = ctx.fillStyle; // normalised: #rrggbb or rgba(...)
    let r = 255, g = 255, b = 255;
    if (c.startsWith('#')) [r, g, b] = [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
    else {
        const m = c.match(/\d+(\.\d+)?/g);
        if (m) [r, g, b] = m.map(Number);
    }
    return 0.299 * r + 0.587 * g + 0.114 * b > 140 ? '#222' : '#eee';
}
