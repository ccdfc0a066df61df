// A small PNG reader for the browser tests: 8-bit RGB or RGBA, not interlaced (what Chromium's
// canvas.toDataURL writes). Returns {width, height, channels, pixel(x, y) -> [r, g, b]}.
import { inflateSync } from 'node:zlib';

export function readPng(bytes) {
    const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
    signature.forEach((b, i) => {
        if (bytes[i] !== b) throw new Error('not a PNG');
    });
    let at = 8, width = 0, height = 0, channels = 0;
    const idat = [];
    while (at < bytes.length) {
        const length = bytes.readUInt32BE(at);
        const type = bytes.toString('latin1', at + 4, at + 8);
        const data = bytes.subarray(at + 8, at + 8 + length);
        if (type === 'IHDR') {
            width = data.readUInt32BE(0);
            height = data.readUInt32BE(4);
            const depth = data[8], color = data[9], interlace = data[12];
            if (depth !== 8 || interlace !== 0 || (color !== 2 && color !== 6))
                throw new Error(`PNG of depth ${depth}, colour type ${color}, interlace ${interlace}: not read here`);
            channels = color === 6 ? 4 : 3;
        } else if (type === 'IDAT') idat.push(data);
        else if (type === 'IEND') break;
        at += 12 + length;
    }
    const raw = inflateSync(Buffer.concat(idat));
    const stride = width * channels;
    const pixels = Buffer.alloc(height * stride);
    // undo each row's filter (PNG spec 9.2)
    for (let y = 0; y < height; ++y) {
        const filter = raw[y * (stride + 1)];
        const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
        for (let i = 0; i < stride; ++i) {
            const a = i >= channels ? pixels[y * stride + i - channels] : 0;
            const b = y > 0 ? pixels[(y - 1) * stride + i] : 0;
            const c = y > 0 && i >= channels ? pixels[(y - 1) * stride + i - channels] : 0;
            let v = line[i];
            if (filter === 1) v += a;
            else if (filter === 2) v += b;
            else if (filter === 3) v += (a + b) >> 1;
            else if (filter === 4) {
                const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
                v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
            } else if (filter !== 0) throw new Error(`PNG filter ${filter}`);
            pixels[y * stride + i] = v & 0xff;
        }
    }
    return {
        width,
        height,
        channels,
        pixel(x, y) {
            const i = y * stride + x * channels;
            return [pixels[i], pixels[i + 1], pixels[i + 2]];
        },
    };
}
