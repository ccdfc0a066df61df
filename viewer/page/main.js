// The handexo viewer page. The C++ side (handexo view) puts the data of the runs into the
// element #handexo-data; the page draws it and computes nothing physical. See ../README.md.

import { captureGrid, captureSequence } from './capture.js';
import { parseParams } from './params.js';
import { LivePage } from './ui.js';
import { Viewer } from './viewer.js';

export const DATA_FORMAT = 'handexo-view';
export const DATA_VERSION = 1;

function readData() {
    const el = document.getElementById('handexo-data');
    const text = el ? el.textContent.trim() : '';
    if (!text.startsWith('{')) throw new Error('this page holds no data: make one with `handexo view RUN_DIR`');
    const data = JSON.parse(text);
    if (data.format !== DATA_FORMAT) throw new Error(`the page's data is not ${DATA_FORMAT} data`);
    if (data.version !== DATA_VERSION)
        throw new Error(`the page's data is version ${data.version}; this page reads version ${DATA_VERSION} (remake it with this handexo)`);
    if (!data.runs || !data.runs.length) throw new Error('the page has no run');
    return data;
}

// the capture report, for `chromium --dump-dom` (the data element goes: the dump stays small)
function report(content) {
    const data = document.getElementById('handexo-data');
    if (data) data.remove();
    const el = document.createElement('script');
    el.type = 'application/json';
    el.id = 'handexo-capture';
    el.textContent = JSON.stringify(content);
    document.body.appendChild(el);
}

function showError(message) {
    const el = document.getElementById('error');
    el.textContent = `handexo viewer: ${message}`;
    el.style.display = 'block';
}

function start() {
    const settings = parseParams(location.search, location.hash);
    if (settings.capture) {
        try {
            const data = readData();
            const viewer = new Viewer(data, { background: settings.background, range: settings.range });
            const loadMs = performance.now();
            const result = settings.capture === 'grid' ? captureGrid(viewer, settings) : captureSequence(viewer, settings);
            const gl = viewer.renderer.getContext();
            const debug = gl.getExtension('WEBGL_debug_renderer_info');
            report({
                version: DATA_VERSION,
                ...result,
                counts: viewer.model.counts(),
                webgl: {
                    version: gl.getParameter(gl.VERSION),
                    renderer: gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER),
                },
                timing: { loadMs, captureMs: performance.now() - loadMs },
            });
        } catch (e) {
            report({ error: e.message || String(e) });
        }
        return;
    }
    try {
        const data = readData();
        performance.mark('handexo: data read');
        const page = new LivePage(data, settings);
        window.handexoViewer = { page, loadMs: performance.now(), counts: page.viewer.model.counts() };
    } catch (e) {
        showError(e.message || String(e));
        window.handexoViewer = { error: e.message || String(e) };
    }
}

start();
