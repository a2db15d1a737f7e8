// Bundles the page into dist/ (checked in, and compiled into
// reachgraph-server): viewer.js with three.js, urdf-loader and the examples
// inside it, minified; index.html and viewer.css as they are; docs.html
// and Redoc's standalone bundle for the API reference.
// `node build.mjs --check` builds into a temporary folder and fails when
// dist/ differs from what the sources make (CI runs it).
import { build } from 'esbuild';
import { copyFileSync, mkdtempSync, readFileSync, readdirSync, rmSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const check = process.argv.includes('--check');
const out = check ? mkdtempSync(join(tmpdir(), 'reachgraph-web-')) : join(here, 'dist');
mkdirSync(out, { recursive: true });

await build({
  entryPoints: [join(here, 'src/viewer.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'eof',
  outfile: join(out, 'viewer.js'),
  logLevel: 'warning',
});
for (const file of ['index.html', 'viewer.css', 'docs.html']) copyFileSync(join(here, 'src', file), join(out, file));
// Redoc's own bundle, as its package publishes it, for the API reference at /docs.
for (const file of ['redoc.standalone.js', 'redoc.standalone.js.LICENSE.txt'])
  copyFileSync(join(here, 'node_modules/redoc/bundles', file), join(out, file));

if (check) {
  const dist = join(here, 'dist');
  const stale = readdirSync(out).filter((file) => {
    try {
      return !readFileSync(join(out, file)).equals(readFileSync(join(dist, file)));
    } catch {
      return true;
    }
  });
  rmSync(out, { recursive: true });
  if (stale.length) {
    console.error(`web/dist is not what web/src makes (${stale.join(', ')}): run 'npm run build' in web/`);
    process.exit(1);
  }
  console.log('web/dist matches web/src');
}
