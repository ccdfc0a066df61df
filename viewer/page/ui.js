// The live page: orbit, zoom and pan (three.js OrbitControls), camera presets, a scrubber that
// reaches every frame (arrow keys step one frame, space plays and pauses), play at a chosen speed,
// the colour map and quantity, the run, and the plot with its cursor.

import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { drawColorBar, drawForceScale, drawFrameInfo, inkFor } from './overlay.js';
import { CAMERAS, QUANTITIES, nearestFrame, selectedFrame } from './params.js';
import { COLORMAPS } from './colormaps.js';
import { Plot } from './plot.js';
import { Viewer } from './viewer.js';

function fillSelect(select, values, value) {
    select.innerHTML = '';
    values.forEach((v, i) => {
        const o = document.createElement('option');
        o.value = typeof v === 'string' ? v : String(i);
        o.textContent = typeof v === 'string' ? v : v.label;
        select.appendChild(o);
    });
    select.value = value;
}

export class LivePage {
    constructor(data, settings) {
        this.data = data;
        this.s = { ...settings };
        const $ = (id) => document.getElementById(id);
        this.el = {
            view: $('view'), gl: $('gl'), overlay: $('overlay'), controls: $('controls'), plot: $('plot'),
            play: $('play'), speed: $('speed'), scrub: $('scrub'), frame: $('frame-label'),
            camera: $('camera'), colormap: $('colormap'), quantity: $('quantity'), run: $('run'),
        };
        document.body.style.background = this.s.background;
        this.viewer = new Viewer(data, { canvas: this.el.gl, pixelRatio: window.devicePixelRatio || 1, background: this.s.background, range: this.s.range });
        performance.mark('handexo: scene built');
        this.controls = new OrbitControls(this.viewer.camera, this.el.overlay);
        this.controls.addEventListener('change', () => this.draw());
        this.plot = new Plot(this.el.plot);
        if (!this.s.controls) this.el.controls.style.display = 'none';
        if (!this.s.plot) this.el.plot.style.display = 'none';
        if (!(this.s.run >= 0 && this.s.run < data.runs.length)) throw new Error(`run ${this.s.run}: the page has runs 0 to ${data.runs.length - 1}`);
        this.run = this.s.run;
        this.frame = selectedFrame(data.runs[this.run].time, this.s);
        this.playing = false;
        this.wire();
        this.layout();
        performance.mark('handexo: laid out');
        this.setCamera(this.s.camera);
        performance.mark('handexo: first frame drawn');
        window.addEventListener('resize', () => this.layout());
        if (this.s.play) this.togglePlay();
    }

    wire() {
        const e = this.el, s = this.s;
        fillSelect(e.camera, CAMERAS, s.camera);
        fillSelect(e.colormap, COLORMAPS, s.colormap);
        fillSelect(e.quantity, QUANTITIES, s.quantity);
        fillSelect(e.run, this.data.runs, String(this.run));
        e.run.parentElement.style.display = this.data.runs.length > 1 ? '' : 'none';
        e.speed.value = String(s.speed);
        e.camera.onchange = () => this.setCamera(e.camera.value);
        e.colormap.onchange = () => { s.colormap = e.colormap.value; this.draw(); };
        e.quantity.onchange = () => { s.quantity = e.quantity.value; this.draw(); };
        e.run.onchange = () => this.setRun(+e.run.value);
        e.speed.onchange = () => { s.speed = +e.speed.value; };
        e.play.onclick = () => this.togglePlay();
        e.scrub.oninput = () => this.setFrame(+e.scrub.value);
        e.plot.onclick = (ev) => {
            const f = this.plot.frameAt(ev.offsetX);
            if (f >= 0) this.setFrame(f);
        };
        window.addEventListener('keydown', (ev) => {
            if (ev.target.tagName === 'SELECT') return;
            const step = { ArrowRight: 1, ArrowLeft: -1, PageUp: 10, PageDown: -10 }[ev.key];
            if (step) {
                ev.preventDefault(); // the scrubber would step a second time
                this.setFrame(this.frame + step);
            } else if (ev.key === ' ') {
                ev.preventDefault();
                this.togglePlay();
            } else if (ev.key === 'Home') this.setFrame(0);
            else if (ev.key === 'End') this.setFrame(this.frames() - 1);
        });
    }

    frames() {
        return this.data.runs[this.run].frames;
    }

    layout() {
        const e = this.el;
        const controlsH = this.s.controls ? e.controls.offsetHeight : 0;
        const plotH = this.s.plot ? 170 : 0;
        const [w, h] = this.s.size || [window.innerWidth, Math.max(120, window.innerHeight - controlsH - plotH)];
        this.width = w;
        this.height = h;
        e.view.style.width = `${w}px`;
        e.view.style.height = `${h}px`;
        const ratio = window.devicePixelRatio || 1;
        e.overlay.width = Math.round(w * ratio);
        e.overlay.height = Math.round(h * ratio);
        e.overlay.style.width = e.gl.style.width = `${w}px`;
        e.overlay.style.height = e.gl.style.height = `${h}px`;
        this.viewer.camera.aspect = w / h;
        this.viewer.camera.updateProjectionMatrix();
        if (this.s.plot) this.plot.setRun(this.data.runs[this.run], this.data.model.muscles, this.s.size ? w : window.innerWidth, plotH);
        e.scrub.max = String(this.frames() - 1);
        this.draw();
    }

    setCamera(name) {
        this.s.camera = name;
        this.el.camera.value = name;
        this.viewer.usePreset(name, this.width / this.height);
        this.controls.target.copy(this.viewer.bounds.center);
        this.controls.update();
        this.draw();
    }

    /** Run `r` at the frame nearest to the time shown. */
    setRun(r) {
        const t = this.data.runs[this.run].time[this.frame];
        this.run = r;
        this.frame = nearestFrame(this.data.runs[r].time, t);
        this.layout();
    }

    setFrame(f) {
        this.frame = Math.max(0, Math.min(this.frames() - 1, Math.round(f)));
        this.draw();
    }

    togglePlay() {
        this.playing = !this.playing;
        this.el.play.textContent = this.playing ? 'pause' : 'play';
        if (!this.playing) return;
        const run = this.data.runs[this.run];
        if (this.frame >= this.frames() - 1) this.frame = 0;
        let last = performance.now(), t = run.time[this.frame];
        const tick = (now) => {
            if (!this.playing) return;
            t += ((now - last) / 1000) * this.s.speed;
            last = now;
            // the last frame at or before t
            let f = this.frame;
            while (f + 1 < run.frames && run.time[f + 1] <= t) ++f;
            this.frame = f;
            this.draw();
            if (f >= run.frames - 1) this.togglePlay();
            else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
    }

    /** Draws the current frame: the 3D view, its labels, the scrubber and the plot cursor. */
    draw() {
        const s = this.s, run = this.data.runs[this.run];
        this.viewer.render(this.run, this.frame, this.width, this.height, s.quantity, s.colormap);
        const ctx = this.el.overlay.getContext('2d');
        const ratio = window.devicePixelRatio || 1;
        ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
        ctx.clearRect(0, 0, this.width, this.height);
        const ink = inkFor(ctx, s.background);
        if (s.labels) {
            const info = { title: this.data.runs.length > 1 ? run.label : '', time: run.time[this.frame], frame: this.frame, frames: run.frames };
            if (run.motorAngleDeg.length)
                Object.assign(info, { motorDeg: run.motorAngleDeg[this.frame], drivenDeg: run.drivenAngleDeg[this.frame], drivenName: run.drivenCoordinate, ringForceZ: run.ringForceZ[this.frame] });
            drawFrameInfo(ctx, 10, 8, info, 1, ink);
            if (s.quantity !== 'none' && run.activation.length)
                drawColorBar(ctx, this.width - 130, 10, 120, Math.min(320, this.height - 40), this.viewer.quantity(s.quantity), s.colormap, 1, ink);
            if (this.data.model.rings.length) drawForceScale(ctx, this.width - 10, this.height - 20, this.data.forceScale, 1, ink, 'right');
        }
        this.el.scrub.value = String(this.frame);
        this.el.frame.textContent = `${this.frame} / ${run.frames - 1}  (${run.time[this.frame].toFixed(3)} s)`;
        this.plot.setFrame(this.frame);
    }

    /** Draws `count` consecutive frames back to back, each finished (gl.finish): ms a frame. */
    measureDraw(count) {
        const gl = this.viewer.renderer.getContext();
        const start = performance.now();
        for (let k = 0; k < count; ++k) {
            this.setFrame(k % this.frames());
            gl.finish();
        }
        return (performance.now() - start) / count;
    }

    /** Plays for `seconds` of wall time from frame 0 and counts the frames drawn (benchmarks). */
    measurePlayback(seconds) {
        return new Promise((resolve) => {
            this.setFrame(0);
            let drawn = 0;
            const start = performance.now();
            const tick = (now) => {
                const run = this.data.runs[this.run];
                this.setFrame(Math.floor(((now - start) / 1000) / (run.time[1] - run.time[0] || 0.001)) % run.frames);
                ++drawn;
                if (now - start < seconds * 1000) requestAnimationFrame(tick);
                else resolve({ frames: drawn, seconds: (now - start) / 1000, fps: drawn / ((now - start) / 1000) });
            };
            requestAnimationFrame(tick);
        });
    }
}
