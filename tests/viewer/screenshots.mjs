// Screenshots of the viewer in headless Chromium (the browser tests' set-up):
//   node tests/viewer/screenshots.mjs PHONG3DS OUTDIR [MODEL]
// MODEL defaults to the bundled sample build/samples/phong_scene.3ds. Writes OUTDIR/both.png
// (the two laws side by side), max.png, pbr.png, and panel.png (Glossiness set to 60 in the
// panel, the panel in view).
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const [bin, outDir, model = path.join(here, '../../build/samples/phong_scene.3ds')] = process.argv.slice(2);
const {default: puppeteer} = await import(pathToFileURL(path.join(here, '../js/node_modules/puppeteer-core/lib/puppeteer/puppeteer-core.js')).href);
fs.mkdirSync(outDir, {recursive: true});
const html = path.resolve(outDir, 'view.html');
execFileSync(bin, ['view', model, '-o', html, '--force']);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
for (const law of ['both', 'max', 'pbr']) {
  const page = await browser.newPage();
  await page.setViewport({width: 1400, height: 760});
  await page.goto(pathToFileURL(html).href + '?law=' + law);
  await page.waitForFunction(() => document.documentElement.dataset.p3dsReady);
  if (law === 'both') {
    await page.screenshot({path: path.join(outDir, 'both.png')});
    await page.evaluate(() => {
      const box = document.querySelector('aside input[type=number][data-key="glossiness"]');
      box.value = '60';
      box.dispatchEvent(new Event('input', {bubbles: true}));
    });
    const aside = await page.$('aside');
    await aside.screenshot({path: path.join(outDir, 'panel.png')});
  } else {
    await page.screenshot({path: path.join(outDir, law + '.png')});
  }
  await page.close();
}
await browser.close();
console.log('screenshots in ' + outDir);
