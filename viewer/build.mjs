// Builds the viewer page template: page/main.js and three.js bundled by esbuild into one IIFE
// script (ES modules do not load from file://), inlined into page/template.html.
// Usage: node build.mjs --out FILE.html   (run by the CMake target handexo_viewer_page)

import { build } from 'esbuild';
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const out = args[args.indexOf('--out') + 1];
if (args.indexOf('--out') < 0 || !out) {
    console.error('usage: node build.mjs --out FILE.html');
    process.exit(2);
}

const result = await build({
    entryPoints: [join(here, 'page', 'main.js')],
    bundle: true,
    format: 'iife',
    target: 'es2020',
    minify: true,
    legalComments: 'inline', // three.js's MIT notice stays in the page
    write: false,
    logLevel: 'warning',
});
// nothing in the script may end its element
const script = result.outputFiles[0].text.replaceAll('</script', '<\\/script');
const template = readFileSync(join(here, 'page', 'template.html'), 'utf8');
const marker = '/*__HANDEXO_VIEWER_SCRIPT__*/';
if (!template.includes(marker)) throw new Error(`page/template.html has no ${marker}`);
const page = template.replace(marker, () => script);
writeFileSync(`${out}.tmp`, page);
renameSync(`${out}.tmp`, out);
console.log(`viewer page template: ${out} (${(page.length / 1024).toFixed(0)} KiB)`);
