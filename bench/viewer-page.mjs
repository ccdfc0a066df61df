// How fast the viewer page is in headless Chromium (SwiftShader WebGL, no GPU): its load time
// (performance.now() when the page is ready: the HTML and its data parsed, the scene built, the
// first frame drawn) and its frame rate while playing (requestAnimationFrame, as a user plays
// it), and the cost of one frame drawn back to back. Talks to Chromium over its DevTools pipe.
// Headless Chromium has no display to pace its frames: with its default vsync emulation even an
// empty page gets about 7 frames a second here. HANDEXO_BENCH_UNTHROTTLED=1 turns vsync and the
// frame-rate limit off, so that the rate is what the page can draw (a browser on a display caps
// it at the display's rate); the compositor then spins and slows the page's loading, so measure
// the load time without it.
// Usage: node bench/viewer-page.mjs PAGE.html [SECONDS [URL_PARAMETERS]]  (PAGE: handexo view RUN_DIR)
import { spawn } from 'node:child_process';
import { rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [page, seconds = '5', parameters = ''] = process.argv.slice(2);
if (!page) {
    console.error('usage: node bench/viewer-page.mjs PAGE.html [SECONDS]');
    process.exit(2);
}
const chromium = process.env.HANDEXO_CHROMIUM || 'chromium';
const url = pathToFileURL(resolve(page)).href + (parameters ? `?${parameters}` : '');
// the page is the window's first page (a page opened later would be a background tab, or need a
// renderer of its own started first)
const browser = spawn(chromium, ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--hide-scrollbars', '--no-first-run', '--window-size=1280,900', `--user-data-dir=/tmp/handexo-bench-${process.pid}`,
    ...(process.env.HANDEXO_BENCH_UNTHROTTLED === '1' ? ['--disable-gpu-vsync', '--disable-frame-rate-limit'] : []),
    '--remote-debugging-pipe', url], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
const profile = `/tmp/handexo-bench-${process.pid}`;

let id = 0, buffer = '';
const waiting = new Map();
browser.stdio[4].on('data', (chunk) => {
    buffer += chunk.toString();
    let end;
    while ((end = buffer.indexOf('\0')) >= 0) {
        const message = JSON.parse(buffer.slice(0, end));
        buffer = buffer.slice(end + 1);
        if (message.id && waiting.has(message.id)) {
            waiting.get(message.id)(message);
            waiting.delete(message.id);
        }
    }
});
function send(method, params = {}, sessionId) {
    return new Promise((done, fail) => {
        const message = { id: ++id, method, params, ...(sessionId ? { sessionId } : {}) };
        waiting.set(message.id, (m) => (m.error ? fail(new Error(`${method}: ${m.error.message}`)) : done(m.result)));
        browser.stdio[3].write(JSON.stringify(message) + '\0');
    });
}
async function evaluate(sessionId, expression) {
    const r = await send('Runtime.evaluate', { expression, awaitPromise: true, returnByValue: true }, sessionId);
    if (r.exceptionDetails) throw new Error(r.exceptionDetails.text);
    return r.result.value;
}

try {
    let target = null;
    for (let k = 0; k < 600 && !target; ++k) {
        const { targetInfos } = await send('Target.getTargets');
        target = targetInfos.find((t) => t.type === 'page' && t.url.startsWith('file:'));
        if (!target) await new Promise((r) => setTimeout(r, 100));
    }
    const { sessionId } = await send('Target.attachToTarget', { targetId: target.targetId, flatten: true });
    let ready = null;
    for (let k = 0; k < 600 && !ready; ++k) {
        ready = await evaluate(sessionId, `window.handexoViewer ? JSON.stringify({loadMs: handexoViewer.loadMs,
            fetchStart: performance.getEntriesByType('navigation')[0].fetchStart, error: handexoViewer.error,
            marks: performance.getEntriesByType('mark').map((m) => [m.name, m.startTime]),
            frames: handexoViewer.page && handexoViewer.page.frames()}) : null`);
        if (!ready) await new Promise((r) => setTimeout(r, 100));
    }
    const info = JSON.parse(ready);
    if (info.error) throw new Error(info.error);
    for (const [name, t] of info.marks) console.log(`  ${name}: ${t.toFixed(0)} ms`);
    const draw = await evaluate(sessionId, 'handexoViewer.page.measureDraw(200)');
    const play = await evaluate(sessionId, `handexoViewer.page.measurePlayback(${Number(seconds)})`);
    console.log(`page ${page}: ${info.frames} frames`);
    console.log(`load time: ready at performance.now() = ${info.loadMs.toFixed(0)} ms, ` +
        `${(info.loadMs - info.fetchStart).toFixed(0)} ms after the file was fetched`);
    console.log(`one frame drawn back to back (with gl.finish): ${draw.toFixed(1)} ms (${(1000 / draw).toFixed(0)} frames/s at most)`);
    console.log(`playing (requestAnimationFrame, ${play.seconds.toFixed(1)} s): ${play.frames} frames, ${play.fps.toFixed(1)} frames/s`);
} catch (e) {
    console.error(`viewer-page: ${e.message}`);
    process.exitCode = 1;
} finally {
    browser.kill();
    browser.on('exit', () => rmSync(profile, { recursive: true, force: true }));
}
