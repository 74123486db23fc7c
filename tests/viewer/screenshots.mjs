// node screenshots.mjs PAGE.html OUT_PREFIX
// Screenshots of a page written by `phong3ds view`, in headless Chromium (as viewer_test.mjs
// drives it): OUT_PREFIX_both.png (both laws side by side with the material panel),
// OUT_PREFIX_max.png ("3ds Max" alone) and OUT_PREFIX_pbr.png ("glTF PBR" alone), 1200×800.
// For the documentation and for looking at a page by eye; the tests do not use it.
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const [page, prefix] = process.argv.slice(2);
if (!page || !prefix) {
  console.error('usage: node screenshots.mjs PAGE.html OUT_PREFIX');
  process.exit(2);
}
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const ppPath = path.join(here, '../js/node_modules/puppeteer-core/lib/puppeteer/puppeteer-core.js');
if (!fs.existsSync(chromium) || !fs.existsSync(ppPath)) {
  console.error(`needs ${chromium} and puppeteer-core (scripts/setup.sh)`);
  process.exit(77);
}
const {default: puppeteer} = await import(pathToFileURL(ppPath).href);
const browser = await puppeteer.launch({
  executablePath: chromium, headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let status = 0;
for (const law of ['both', 'max', 'pbr']) {
  const p = await browser.newPage();
  await p.setViewport({width: 1200, height: 800});
  await p.goto(pathToFileURL(path.resolve(page)).href + `?law=${law}`, {waitUntil: 'load', timeout: 120000});
  await p.waitForFunction(() => document.documentElement.dataset.p3dsReady, {timeout: 120000}).catch(() => {});
  if ((await p.evaluate(() => document.documentElement.dataset.p3dsReady)) !== '1') {
    console.error(`${page}: the viewer did not get ready (?law=${law})`);
    status = 1;
  }
  await p.screenshot({path: `${prefix}_${law}.png`});
  console.log(`${prefix}_${law}.png`);
  await p.close();
}
await browser.close();
process.exit(status);
