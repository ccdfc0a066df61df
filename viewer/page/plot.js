// The plot under the live view: the driven finger angle and the motor angle (deg), the ring force
// z (N) and every muscle's activation against time, three panels side by side, with a cursor at
// the frame shown. The curves are drawn once a run; a frame change redraws only the cursor.

const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf'];
const FONT = '11px "DejaVu Sans", Arial, sans-serif';

function range(seriesList) {
    let lo = Infinity, hi = -Infinity;
    for (const s of seriesList)
        for (const v of s.values)
            if (v !== null && Number.isFinite(v)) {
                lo = Math.min(lo, v);
                hi = Math.max(hi, v);
            }
    if (!(hi > lo)) [lo, hi] = [Number.isFinite(lo) ? lo - 1 : 0, Number.isFinite(hi) ? hi + 1 : 1];
    const pad = 0.05 * (hi - lo);
    return [lo - pad, hi + pad];
}

/** The panels of `run`: title, and series {name, values, color}. */
export function plotPanels(run, muscles) {
    const panels = [];
    if (run.drivenAngleDeg && run.drivenAngleDeg.length)
        panels.push({
            title: 'angle (deg)',
            series: [
                { name: run.drivenCoordinate, values: run.drivenAngleDeg, color: PALETTE[0] },
                { name: 'motor', values: run.motorAngleDeg, color: PALETTE[1] },
            ],
        });
    if (run.ringForceZ && run.ringForceZ.length)
        panels.push({ title: 'ring force z (N)', series: [{ name: 'load cell z', values: run.ringForceZ, color: PALETTE[2] }] });
    if (run.activation && run.activation.length)
        panels.push({
            title: 'activation',
            series: muscles.map((m, i) => ({ name: m.name, values: run.activation[i], color: PALETTE[i % PALETTE.length] })),
        });
    return panels;
}

export class Plot {
    constructor(canvas) {
        this.canvas = canvas;
        this.background = null;
    }

    /** Draws the curves of `run` (a page run) into the canvas, `width` x `height` CSS pixels. */
    setRun(run, muscles, width, height) {
        const ratio = window.devicePixelRatio || 1;
        this.canvas.width = Math.round(width * ratio);
        this.canvas.height = Math.round(height * ratio);
        this.canvas.style.width = `${width}px`;
        this.canvas.style.height = `${height}px`;
        this.run = run;
        this.width = width;
        this.height = height;
        this.ratio = ratio;
        this.panels = plotPanels(run, muscles);
        // the curves go onto a canvas of their own, copied under each cursor (no pixel read-back)
        this.background = document.createElement('canvas');
        this.background.width = this.canvas.width;
        this.background.height = this.canvas.height;
        const ctx = this.background.getContext('2d');
        ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
        ctx.fillStyle = '#fff';
        ctx.fillRect(0, 0, width, height);
        ctx.font = FONT;
        const t = run.time, t0 = t[0], t1 = t[t.length - 1] > t0 ? t[t.length - 1] : t0 + 1;
        const n = Math.max(1, this.panels.length), gap = 12, left = 42, bottom = 18, top = 16;
        const w = (width - gap * (n + 1)) / n;
        this.x = (time, k) => gap + k * (w + gap) + left + ((time - t0) / (t1 - t0)) * (w - left - 8);
        this.panels.forEach((p, k) => {
            const [lo, hi] = range(p.series);
            const x0 = gap + k * (w + gap) + left, x1 = x0 + w - left - 8;
            const y = (v) => top + (1 - (v - lo) / (hi - lo)) * (height - top - bottom);
            ctx.strokeStyle = '#999';
            ctx.strokeRect(x0 + 0.5, top + 0.5, x1 - x0, height - top - bottom);
            ctx.fillStyle = '#333';
            ctx.textAlign = 'left';
            ctx.textBaseline = 'top';
            ctx.fillText(p.title, x0, 2);
            ctx.textAlign = 'right';
            ctx.textBaseline = 'middle';
            ctx.fillText(+hi.toPrecision(3), x0 - 3, top + 4);
            ctx.fillText(+lo.toPrecision(3), x0 - 3, height - bottom - 4);
            ctx.textAlign = 'center';
            ctx.textBaseline = 'top';
            ctx.fillText(`${t0.toFixed(1)}`, x0, height - bottom + 3);
            ctx.fillText(`${t1.toFixed(1)} s`, x1, height - bottom + 3);
            p.series.forEach((s, i) => {
                ctx.strokeStyle = s.color;
                ctx.lineWidth = 1.3;
                ctx.beginPath();
                let pen = false;
                for (let f = 0; f < t.length; ++f) {
                    const v = s.values[f];
                    if (v === null || !Number.isFinite(v)) {
                        pen = false;
                        continue;
                    }
                    const px = this.x(t[f], k), py = y(v);
                    if (pen) ctx.lineTo(px, py);
                    else ctx.moveTo(px, py);
                    pen = true;
                }
                ctx.stroke();
                ctx.fillStyle = s.color;
                ctx.textAlign = 'right';
                ctx.fillText(s.name, x1 - 2, top + 3 + 12 * i);
            });
        });
        this.setFrame(0);
    }

    /** The cursor at `frame`. */
    setFrame(frame) {
        if (!this.background) return;
        const ctx = this.canvas.getContext('2d');
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.drawImage(this.background, 0, 0);
        ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
        ctx.strokeStyle = '#000';
        ctx.lineWidth = 1;
        this.panels.forEach((p, k) => {
            const px = Math.round(this.x(this.run.time[frame], k)) + 0.5;
            ctx.beginPath();
            ctx.moveTo(px, 16);
            ctx.lineTo(px, this.height - 18);
            ctx.stroke();
        });
    }

    /** The frame under the CSS x coordinate `px` (a click on the plot), or -1. */
    frameAt(px) {
        if (!this.panels || !this.panels.length) return -1;
        const t = this.run.time;
        for (let k = 0; k < this.panels.length; ++k) {
            const a = this.x(t[0], k), b = this.x(t[t.length - 1], k);
            if (px >= a - 2 && px <= b + 2) {
                const time = t[0] + ((px - a) / (b - a || 1)) * (t[t.length - 1] - t[0]);
                let best = 0;
                for (let f = 0; f < t.length; ++f) if (Math.abs(t[f] - time) < Math.abs(t[best] - time)) best = f;
                return best;
            }
        }
        return -1;
    }
}
