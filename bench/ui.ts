/**
 * `npm run bench:ui`: the app as a student uses it, measured in headless
 * Chromium on the built site at 1280×720. Real input events through
 * Playwright: orbit drag, light drag, eye drag, 2D-lab drag, a slider held
 * with the arrow keys, a number typed; for the default scene, the teapot and
 * the five-light exercise. Per interaction: the frame interval (p50, p95),
 * the longest main-thread task and the script time per frame.
 *
 * `--baseline REV` builds REV too (a git revision, in a temporary worktree)
 * and measures both builds interleaved in rounds (the order alternating), so
 * their ratio comes from one run. `--rounds N` (default 3). `--software` measures every build
 * twice, interleaved: in Chromium as it runs on SwiftShader's GPU path, and with the page rastered
 * and composited in software (as Chromium does where it cannot use the GPU, and as the browser
 * tests run; WebGL is SwiftShader in both).
 * Writes bench/results/ui.json and the "Interaction" section of docs/performance.md
 * (bench/ui-report.ts; `--report-only` writes the section again from ui.json without measuring).
 * `--scene teapot` and `--interaction "light drag"` (comma lists) measure only those cells and print
 * them without writing anything.
 */
import { chromium, type Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { chromiumArgs, findChromium, testChromiumArgs } from '../tests/browser/find-chromium';
import { replaceSection, sectionOf } from './report';
import { heading, interactionNames, uiSection, type UiResults } from './ui-report';

const arg = (name: string) => {
  const i = process.argv.indexOf(name);
  return i >= 0 ? process.argv[i + 1] : undefined;
};
const baselineRev = arg('--baseline');
const rounds = Number(arg('--rounds') ?? 3);
const software = process.argv.includes('--software');
const root = resolve(import.meta.dirname, '..');

function build(dir: string): string {
  const out = mkdtempSync(join(tmpdir(), 'phong-lab-ui-'));
  execFileSync('npx', ['vite', 'build', '--outDir', out, '--emptyOutDir', '--logLevel', 'error'], { cwd: dir, stdio: 'inherit' });
  return out;
}

function serve(dir: string): Promise<{ server: Server; url: string }> {
  const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf' };
  const server = createServer((req, res) => {
    let file = normalize(join(dir, decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)));
    if (!file.startsWith(dir)) return void res.writeHead(403).end();
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) return void res.writeHead(404).end();
    res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${(server.address() as { port: number }).port}/` })));
}

interface Sample { frames: number[]; longest: number; scriptPerFrame: number; images: number[]; imageCount: number }

const allScenes = [['default', 'sphere'], ['teapot', 'shinyThree'], ['five lights', 'fiveLights']] as const;
/** `--scene teapot,default` and `--interaction "light drag"`: a first look at some cells; writes no report */
const sceneFilter = arg('--scene')?.split(','), interactionFilter = arg('--interaction')?.split(',');
const scenes = allScenes.filter(([name]) => !sceneFilter || sceneFilter.includes(name));
const interactions = interactionNames.filter((what) => !interactionFilter || interactionFilter.includes(what));
if (!scenes.length || !interactions.length) throw new Error(`--scene takes ${allScenes.map(([n]) => n).join(', ')}; --interaction takes ${interactionNames.join(', ')}`);
type Interaction = (typeof interactions)[number];

async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => {
    const app = (window as unknown as { phongLab?: { store: { pending: boolean }; view: { renderer: { pending: boolean; stats: { frames: number } } | null } } }).phongLab;
    const r = app?.view.renderer;
    return !!app && !app.store.pending && (!r || (!r.pending && r.stats.frames > 0));
  }, null, { timeout: 60_000 });
  // the shader lab loads and compiles when the page is idle: not inside a measured interaction
  await page.locator('.lab-editor .cm-editor').waitFor({ timeout: 60_000 });
  await page.waitForTimeout(300);
  // and the GPU has done what it was given: the warm-up's last draws (on SwiftShader the pipeline of a
  // program is built at its first draw, 50-250 ms after the page counts as idle) would otherwise be
  // waited for by the interaction's first frame (measured on 2026-12-22: 75-230 ms left after the wait above)
  await page.evaluate(() => {
    const gl = (window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext } | null } } }).phongLab.view.renderer?.gl;
    gl?.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  });
}

/** Runs one interaction; returns false where the build has nothing to interact with (an older build without the eye handle). */
async function interact(page: Page, what: Interaction): Promise<boolean> {
  const canvas = (await page.locator('.view3d-canvas').boundingBox())!;
  const drag = async (x: number, y: number, dx: number, dy: number) => {
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 40; i++) await page.mouse.move(x + (dx * i) / 40, y + (dy * i) / 40);
    await page.mouse.up();
  };
  switch (what) {
    case 'orbit drag':
      await drag(canvas.x + 20, canvas.y + canvas.height - 30, 160, -40);
      return true;
    case 'light drag': {
      // a light whose dot is on the canvas and not under another handle
      const at = await page.evaluate(() => {
        const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null; canvas: HTMLCanvasElement }; store: { state: { lights: { position: number[]; enabled: boolean }[] } } } }).phongLab;
        const r = app.view.canvas.getBoundingClientRect();
        for (const l of app.store.state.lights) {
          const q = l.enabled ? app.view.project(l.position) : null;
          if (!q || q[0] < 10 || q[1] < 10 || q[0] > r.width - 10 || q[1] > r.height - 10) continue;
          const hit = document.elementFromPoint(r.left + q[0], r.top + q[1]);
          // the canvas, or the tip of L lying over the dot (the nearer of the two is grabbed)
          if (hit === app.view.canvas || hit?.classList.contains('tip-handle')) return q;
        }
        return null;
      });
      if (!at) return false;
      await drag(canvas.x + at[0], canvas.y + at[1], -60, 40);
      return true;
    }
    case 'eye drag': {
      const eye = page.locator('.view3d-overlay .eye-handle');
      if (!(await eye.count())) return false;
      const b = (await eye.boundingBox())!;
      await drag(b.x + b.width / 2, b.y + b.height / 2, -50, -30);
      return true;
    }
    case '2D-lab drag': {
      const h = page.locator('svg.lab2d g.handle[data-handle="light"]');
      await h.scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
      const b = (await h.boundingBox())!;
      await drag(b.x + b.width / 2, b.y + b.height / 2, -40, 20);
      await page.evaluate(() => window.scrollTo(0, 0));
      return true;
    }
    case 'slider held (keys)': {
      const slider = page.locator('#controls input[type="range"][data-param="n"]');
      await slider.focus();
      // held as a keyboard holds a key: one keydown, then the operating system's repeats (about 30 a
      // second) for a second; 30 presses sent as fast as Playwright can fell into 5-7 frames, too few
      // for a p95 (measured on 2026-12-22: one slow frame among them was the interaction's p95)
      await page.keyboard.down('ArrowRight');
      for (let i = 1; i < 30; i++) {
        await page.waitForTimeout(33);
        await page.keyboard.down('ArrowRight');
      }
      await page.keyboard.up('ArrowRight');
      return true;
    }
    case 'number typed': {
      const field = page.locator('#controls input[data-param="n-value"]');
      await field.focus();
      for (const text of ['12', '48', '7', '100', '64']) {
        await field.fill('');
        await page.keyboard.type(text, { delay: 30 });
        await page.keyboard.press('Enter');
      }
      return true;
    }
  }
}

async function measure(page: Page, what: Interaction): Promise<Sample | null> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  // a string, not a function: tsx would wrap inner functions in a helper the page does not have
  await page.evaluate(`(() => {
    const w = window;
    w.__bench = { frames: [], images: [], imageCount: 0, longest: 0, run: true };
    // the 3D view's new images: frames in which the renderer's count of drawn frames moved
    const stats = w.phongLab?.view?.renderer?.stats;
    let drawn = stats ? stats.frames : 0, lastImage = -1;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__bench.longest = Math.max(w.__bench.longest, e.duration);
    }).observe({ type: 'longtask' });
    let last = performance.now();
    const tick = (t) => {
      if (!w.__bench.run) return;
      w.__bench.frames.push(t - last);
      last = t;
      if (stats && stats.frames !== drawn) {
        drawn = stats.frames;
        w.__bench.imageCount++;
        if (lastImage >= 0) w.__bench.images.push(t - lastImage);
        lastImage = t;
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  })()`);
  const metric = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'ScriptDuration')!.value;
  const stateNow = () => page.evaluate(() => JSON.stringify((window as unknown as { phongLab: { store: { state: unknown } } }).phongLab.store.state));
  const before = await stateNow();
  const s0 = await metric();
  const ok = await interact(page, what);
  const s1 = await metric();
  // an interaction that changed nothing measured nothing: say so rather than report an idle page as fast
  if (ok && (await stateNow()) === before) console.warn(`${what}: the state did not change (the input missed its target)`);
  const r = await page.evaluate(() => {
    const w = window as unknown as { __bench: { frames: number[]; images: number[]; imageCount: number; longest: number; run: boolean } };
    w.__bench.run = false;
    return { frames: w.__bench.frames.slice(1), images: w.__bench.images, imageCount: w.__bench.imageCount, longest: w.__bench.longest };
  });
  await cdp.detach();
  if (!ok) return null;
  return { frames: r.frames, images: r.images, imageCount: r.imageCount, longest: r.longest, scriptPerFrame: ((s1 - s0) * 1000) / Math.max(1, r.frames.length) };
}

const quantile = (xs: number[], q: number) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN;
};

/**
 * What this browser and machine can do at best, measured in the same run: the
 * frame interval of a page that changes one small element per frame (every
 * DOM change goes through the compositor, which SwiftShader runs on the CPU),
 * and of one that only clears a WebGL canvas of the 3D view's size.
 */
async function floor(browser: import('@playwright/test').Browser, what: 'DOM' | 'WebGL'): Promise<number[]> {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.setContent('<body style="margin:0"><div id="d" style="width:40px;height:20px"></div><canvas id="c" width="560" height="440"></canvas></body>');
  const frames = await page.evaluate(`new Promise((ok) => {
    const d = document.getElementById('d'), gl = document.getElementById('c').getContext('webgl2');
    const f = []; let last = performance.now();
    const tick = (t) => {
      f.push(t - last); last = t;
      if (${what === 'WebGL'}) { gl.clearColor(f.length % 2, 0, 0, 1); gl.clear(gl.COLOR_BUFFER_BIT); }
      else d.style.background = 'rgb(' + (f.length % 255) + ',0,0)';
      if (f.length < 90) requestAnimationFrame(tick); else ok(f.slice(10));
    };
    requestAnimationFrame(tick);
  })`) as number[];
  await page.close();
  return frames;
}

/** the Interaction section of docs/performance.md from a run's results, its notes block kept */
function writeReport(data: UiResults): void {
  const doc = join(root, 'docs/performance.md');
  const section = uiSection(data, existsSync(doc) ? sectionOf(readFileSync(doc, 'utf8'), heading) : null);
  replaceSection(doc, section);
  console.log(section);
}

if (process.argv.includes('--report-only')) {
  writeReport(JSON.parse(readFileSync(join(root, 'bench/results/ui.json'), 'utf8')) as UiResults);
  process.exit(0);
}

const builds: Array<{ name: string; dir: string }> = [{ name: 'current', dir: build(root) }];
let worktree: string | null = null;
if (baselineRev) {
  worktree = mkdtempSync(join(tmpdir(), 'phong-lab-baseline-'));
  rmSync(worktree, { recursive: true });
  execFileSync('git', ['worktree', 'add', '--detach', worktree, baselineRev], { cwd: root, stdio: 'inherit' });
  symlinkSync(join(root, 'node_modules'), join(worktree, 'node_modules'));
  builds.push({ name: `baseline ${baselineRev}`, dir: build(worktree) });
}
const servers = await Promise.all(builds.map((b) => serve(b.dir)));
/** the browsers measured: SwiftShader's GPU path, and (--software) the page composited in software */
const browsers = [{ name: '', browser: await chromium.launch({ executablePath: findChromium(), args: chromiumArgs }) }];
if (software) browsers.push({ name: ', composited in software', browser: await chromium.launch({ executablePath: findChromium(), args: testChromiumArgs }) });
/** every build in every browser */
const variants = builds.flatMap((b, bi) => browsers.map((w) => ({ name: `${b.name}${w.name}`, bi, browser: w.browser })));
const results: Record<string, Record<string, Record<string, Sample[]>>> = {};
const floors = browsers.map(() => ({ DOM: [] as number[][], WebGL: [] as number[][] }));
try {
  for (let round = 0; round < rounds; round++) {
    for (const [wi, w] of browsers.entries()) for (const what of ['DOM', 'WebGL'] as const) floors[wi][what].push(await floor(w.browser, what));
    // the builds and browsers alternate which goes first, so drift over the run falls on all alike
    const order = variants.map((_, i) => i);
    if (round % 2 === 1) order.reverse();
    for (const vi of order) {
      const { bi, browser } = variants[vi];
      const name = variants[vi].name;
      const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
      page.on('pageerror', (e) => console.error(`${name}: page error: ${e.message}`));
      await page.goto(servers[bi].url);
      await settle(page);
      for (const [sceneName, preset] of scenes) {
        await page.locator('#preset').selectOption(preset);
        await settle(page);
        for (const what of interactions) {
          // every interaction starts from the preset's own view (an orbit before it would move the eye off screen)
          await page.locator('#preset').selectOption(preset === 'sphere' ? 'reflection' : 'sphere');
          await page.locator('#preset').selectOption(preset);
          // and from the top of the page (a focused field in the controls may have scrolled it)
          await page.evaluate(() => {
            (document.activeElement as HTMLElement | null)?.blur();
            window.scrollTo(0, 0);
          });
          await settle(page);
          const sample = await measure(page, what);
          await settle(page);
          if (!sample) continue;
          ((results[name] ??= {})[sceneName] ??= {})[what] ??= [];
          results[name][sceneName][what].push(sample);
          console.log(`round ${round + 1} ${name} ${sceneName} ${what}: p50 ${quantile(sample.frames, 0.5).toFixed(1)} ms, p95 ${quantile(sample.frames, 0.95).toFixed(1)} ms, longest task ${sample.longest.toFixed(0)} ms, script ${sample.scriptPerFrame.toFixed(1)} ms/frame, ${sample.imageCount} 3D images`);
        }
      }
      await page.close();
    }
  }
} finally {
  for (const w of browsers) await w.browser.close();
  for (const s of servers) s.server.close();
  if (worktree) execFileSync('git', ['worktree', 'remove', '--force', worktree], { cwd: root });
}

// every round's frames pooled per build, scene and interaction
const summary: Record<string, unknown> = {};
for (const [sceneName] of scenes) {
  for (const what of interactions) {
    const cells = variants.map((b) => {
      const samples = results[b.name]?.[sceneName]?.[what];
      if (!samples?.length) return null;
      const frames = samples.flatMap((s) => s.frames);
      const perRound = samples.map((s) => quantile(s.frames, 0.5));
      const images = samples.flatMap((s) => s.images);
      // a typed number's images follow the typing, not the renderer
      const image = what === 'number typed' || !images.length ? undefined : { mean: images.reduce((a, b) => a + b, 0) / images.length, p95: quantile(images, 0.95), count: quantile(samples.map((s) => s.imageCount), 0.5) };
      return { p50: quantile(frames, 0.5), p95: quantile(frames, 0.95), longest: Math.max(...samples.map((s) => s.longest)), script: quantile(samples.map((s) => s.scriptPerFrame), 0.5), p50Range: [Math.min(...perRound), Math.max(...perRound)], image };
    });
    const bucket = (summary[sceneName] ??= {}) as Record<string, unknown>;
    bucket[what] = Object.fromEntries(variants.map((b, i) => [b.name, cells[i]]));
  }
}
for (const [wi, w] of browsers.entries()) {
  for (const what of ['DOM', 'WebGL'] as const) {
    const all = floors[wi][what].flat(), perRound = floors[wi][what].map((f) => quantile(f, 0.5));
    summary[`floor ${what}${w.name}`] = { p50: quantile(all, 0.5), p95: quantile(all, 0.95), p50Range: [Math.min(...perRound), Math.max(...perRound)] };
  }
}
if (sceneFilter || interactionFilter) {
  console.log(JSON.stringify(summary, null, 1));
  process.exit(0);
}
mkdirSync(join(root, 'bench/results'), { recursive: true });
const data: UiResults = { date: new Date().toISOString(), rounds, builds: variants.map((b) => b.name), summary, options: { baseline: baselineRev, software } };
writeFileSync(join(root, 'bench/results/ui.json'), `${JSON.stringify(data, null, 1)}\n`);
writeReport(data);

