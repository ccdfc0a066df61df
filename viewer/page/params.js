// The page's URL parameters (after ? or #, as a=1&b=2), read into settings with defaults.
//   frame=K | time=T      the frame shown (T: the nearest frame)        default: 0
//   run=K                 which run of the page (0-based)                default: 0
//   camera=NAME           fig2b | fig12 | top | side                     default: fig2b
//   colormap=NAME         classic | modern | viridis                     default: classic
//   quantity=NAME         activation | force | normalized_force | none   default: activation
//   background=COLOUR     a CSS colour (white, black, #102030)           default: white
//   range=MIN,MAX         the colour bar's ends                          default: the data's
//   size=WxH              the 3D view's size in pixels                   default: the window
//   controls=0            no controls and no plot (a clean picture)
//   plot=0                no plot
//   labels=0              no time, motor angle, colour bar or labels on the view
//   play=1, speed=S       start playing, at S times real time            default: 0, 1
// Pictures (handexo snapshot):
//   capture=grid          one image of runs x frames: runs=0,1 (rows), times=0.2,0.4 or
//                         frames=10,20 (columns), titles=A|B (column titles)
//   capture=sequence      one image a frame: frames=0,10,20 or frames=0:1500:10, of runs=K

import { COLORMAPS } from './colormaps.js';

export const CAMERAS = ['fig2b', 'fig12', 'top', 'side'];
export const QUANTITIES = ['activation', 'force', 'normalized_force', 'none'];

function list(text) {
    return text === undefined || text === '' ? [] : text.split(',');
}

function numbers(text, what) {
    return list(text).map((s) => {
        const v = Number(s);
        if (s.trim() === '' || !Number.isFinite(v)) throw new Error(`${what}: '${s}' is not a number`);
        return v;
    });
}

// "a:b:step" or "a:b" or a list "a,b,c"
function frameList(text) {
    if (text === undefined || text === '') return [];
    if (text.includes(':')) {
        const [a, b, step = 1] = numbers(text.replaceAll(':', ','), 'frames');
        if (!(step > 0) || b < a) throw new Error(`frames '${text}': expected FIRST:LAST:STEP`);
        const out = [];
        for (let f = a; f <= b; f += step) out.push(f);
        return out;
    }
    return numbers(text, 'frames');
}

function choice(value, choices, fallback, what) {
    if (value === undefined || value === '') return fallback;
    if (!choices.includes(value)) throw new Error(`${what} '${value}': one of ${choices.join(', ')}`);
    return value;
}

function flag(value, fallback) {
    if (value === undefined || value === '') return fallback;
    return !(value === '0' || value === 'false' || value === 'no');
}

/** The settings of `search` and `hash` (location.search, location.hash); throws naming a bad one. */
export function parseParams(search = '', hash = '') {
    const p = {};
    for (const part of [search.replace(/^\?/, ''), hash.replace(/^#/, '')])
        for (const [k, v] of new URLSearchParams(part)) p[k] = v;
    const s = {
        frame: p.frame === undefined ? undefined : numbers(p.frame, 'frame')[0],
        time: p.time === undefined ? undefined : numbers(p.time, 'time')[0],
        run: p.run === undefined ? 0 : numbers(p.run, 'run')[0],
        camera: choice(p.camera, CAMERAS, 'fig2b', 'camera'),
        colormap: choice(p.colormap, COLORMAPS, 'classic', 'colormap'),
        quantity: choice(p.quantity, QUANTITIES, 'activation', 'quantity'),
        background: p.background || 'white',
        size: null,
        range: null,
        controls: flag(p.controls, true),
        plot: flag(p.plot, true),
        labels: flag(p.labels, true),
        play: flag(p.play, false),
        speed: p.speed === undefined ? 1 : numbers(p.speed, 'speed')[0],
        capture: choice(p.capture, ['grid', 'sequence'], null, 'capture'),
        runs: numbers(p.runs, 'runs'),
        times: numbers(p.times, 'times'),
        frames: frameList(p.frames),
        titles: p.titles === undefined || p.titles === '' ? [] : p.titles.split('|'),
    };
    if (p.size) {
        const m = /^(\d+)x(\d+)$/.exec(p.size);
        if (!m || +m[1] < 16 || +m[2] < 16 || +m[1] > 8192 || +m[2] > 8192)
            throw new Error(`size '${p.size}': expected WIDTHxHEIGHT in pixels (16 to 8192)`);
        s.size = [+m[1], +m[2]];
    }
    if (p.range !== undefined) {
        const r = numbers(p.range, 'range');
        if (r.length !== 2 || !(r[1] > r[0])) throw new Error(`range '${p.range}': expected MIN,MAX with MIN < MAX`);
        s.range = r;
    }
    if (!(s.speed > 0)) throw new Error(`speed '${p.speed}' must be > 0`);
    if (!s.controls) s.plot = false;
    return s;
}

/** The frame nearest to time `t` in the increasing `times`. */
export function nearestFrame(times, t) {
    let lo = 0, hi = times.length - 1;
    if (t <= times[0]) return 0;
    if (t >= times[hi]) return hi;
    while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (times[mid] <= t) lo = mid;
        else hi = mid;
    }
    return t - times[lo] <= times[hi] - t ? lo : hi;
}

/** The frame a setting selects: `frame`, else the nearest to `time`, else 0; checked. */
export function selectedFrame(times, settings) {
    const n = times.length;
    if (settings.frame !== undefined) {
        if (!Number.isInteger(settings.frame) || settings.frame < 0 || settings.frame >= n)
            throw new Error(`frame ${settings.frame}: the run has frames 0 to ${n - 1}`);
        return settings.frame;
    }
    if (settings.time !== undefined) return nearestFrame(times, settings.time);
    return 0;
}
