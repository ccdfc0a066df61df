// Colour maps for muscle quantities. Each maps a value a in [0, 1] (clamped; NaN: no value) to an
// sRGB colour with components in [0, 1]; bytes are round(255 c).
//   classic  OpenSim's Muscle::computePathColor: (a, 0, 1 - a)
//   modern   the OpenSim GUI's default map (ModernPathColorMap): 0.1 x classic + 0.9 x
//            (0.13 + 0.32 a, 0.16 - 0.11 a, 0.89 - 0.84 a)
//   viridis  matplotlib's viridis (viridis.js)
// The colours are sRGB: three.js must be told so (Color.setRGB(r, g, b, SRGBColorSpace)), or it
// takes them as linear and the screen shows (149, 0, 218) for classic at 0.3 instead of
// (77, 0, 179).

import { VIRIDIS } from './viridis.js';

export const COLORMAPS = ['classic', 'modern', 'viridis'];

// what a muscle with no value (NaN, a failed frame) is drawn in
export const NO_VALUE = [0.6, 0.6, 0.6];

export function clamp01(a) {
    return Math.min(1, Math.max(0, a));
}

function classic(a) {
    return [a, 0, 1 - a];
}

function modern(a) {
    const raw = classic(a);
    const mapped = [0.13 + 0.32 * a, 0.16 - 0.11 * a, 0.89 - 0.84 * a];
    return raw.map((c, i) => 0.1 * c + 0.9 * mapped[i]);
}

function viridis(a) {
    return VIRIDIS[Math.min(255, Math.floor(256 * a))].map((b) => b / 255);
}

const MAPS = { classic, modern, viridis };

/** The sRGB colour (components in [0, 1]) of `a` under map `name`. */
export function colorOf(name, a) {
    const map = MAPS[name];
    if (!map) throw new Error(`unknown colour map '${name}' (one of ${COLORMAPS.join(', ')})`);
    if (a === null || Number.isNaN(a)) return NO_VALUE.slice();
    return map(clamp01(a));
}

/** The same as bytes 0-255, as a screen shows them. */
export function colorBytes(name, a) {
    return colorOf(name, a).map((c) => Math.round(255 * c));
}

/** `value` of a quantity with colour-bar ends `min` and `max`, as a fraction in [0, 1]. */
export function fraction(value, min, max) {
    if (value === null || Number.isNaN(value)) return NaN;
    return max > min ? clamp01((value - min) / (max - min)) : 0;
}
