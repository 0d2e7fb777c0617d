import { expect, test, type Page } from '@playwright/test';
import { stages } from '../../src/lesson/shader-stages';
import { linkFollows, nextFrames, settle } from './helpers';

async function openStage(page: Page, n: number) {
  await page.locator(`.lab-stages [data-stage="${n}"]`).click();
  await expect(page.locator(`.lab-stages [data-stage="${n}"]`)).toHaveAttribute('aria-pressed', 'true');
}

/** Replaces the editor's text by typing it (real input events into CodeMirror), then compiles. */
async function type(page: Page, code: string) {
  const content = page.locator('.lab-editor .cm-content');
  await content.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Delete');
  await page.keyboard.insertText(code);
  await page.locator('.lab-tools [data-action="compile"]').click();
}

test.beforeEach(async ({ page }) => {
  await page.goto('/');
  await settle(page);
});

test('the model solution of every stage passes', async ({ page }) => {
  for (let i = 0; i < stages.length; i++) {
    await openStage(page, i + 1);
    await type(page, stages[i].solution);
    await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'true');
    const max = Number(await page.locator('.lab-metrics').getAttribute('data-max'));
    expect(max).toBeLessThanOrEqual(0.5);
  }
});

test('the starting code is no attempt (neutral status), and the typical mistakes fail with their own hints', async ({ page }) => {
  await openStage(page, 1);
  await page.locator('.lab-tools [data-action="compile"]').click();
  // not a red "not yet" before anything was typed: the images show the goal
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-neutral/);
  await expect(page.locator('.lab-status')).not.toHaveAttribute('data-passed', /.*/);
  await expect(page.locator('.lab-hints li')).toHaveCount(0);
  const cases: Array<[number, (s: string) => string, string]> = [
    [2, (s) => s.replace('vec3 N = normalize(normal);', 'vec3 N = normal;'), 'lab.hint.noNormalize'],
    [2, (s) => s.replace('normalize(u_lightPosition[i] - P)', 'normalize(P - u_lightPosition[i])'), 'lab.hint.reversedL'],
    [2, (s) => s.replace('max(0.0, dot(N, L))', 'dot(N, L)'), 'lab.hint.noMaxDiffuse'],
    // pow of a negative number: NaN on some drivers, |x|^n on others (SwiftShader)
    [3, (s) => s.replace('pow(max(0.0, dot(R, V)), u_n)', 'pow(dot(R, V), u_n)'), 'lab.hint.noMaxSpecular|lab.hint.nan'],
    [5, (s) => s.replace('return fatt * (diffuse + specular);', 'return diffuse + specular;'), 'lab.hint.noAttenuation'],
    [6, (s) => s.replace('transpose(inverse(mat3(u_modelView))) * nObject', 'mat3(u_modelView) * nObject'), 'lab.hint.normalsByM'],
    [6, (s) => s.replace('(u_view * vec4(u_lightWorld[i], 1.0)).xyz', 'u_lightWorld[i]'), 'lab.hint.lightWorld'],
    // the light in world coordinates also before stage 6, where the template passes both
    [2, (s) => s.replace('normalize(u_lightPosition[i] - P)', 'normalize(u_lightWorld[i] - P)'), 'lab.hint.lightWorld'],
    [2, (s) => s.replace('normalize(u_lightPosition[i] - P)', '(u_lightPosition[i] - P)'), 'lab.hint.lNotNormalized'],
    [2, (s) => s.replace('u_Id[i] * u_kd * max', 'vec3(dot(u_Id[i], u_kd)) * max'), 'lab.hint.IdKdDot'],
    [3, (s) => s.replace('vec3 R = 2.0 * N * NdotL - L;', 'vec3 R = 2.0 * N * NdotL + L;'), 'lab.hint.plusL'],
    [3, (s) => s.replace('vec3 V = normalize(-P);', 'vec3 V = normalize(P);'), 'lab.hint.vFromP'],
    // stage 4's whole point: reflect wants the incident vector −L
    [4, (s) => s.replace('reflect(-L, N)', 'reflect(L, N)'), 'lab.hint.reflectLN'],
    // light 2 of stage 5 has c₁ < 1: without min(1, ·) f_att exceeds 1 near it
    [5, (s) => s.replace('min(1.0, 1.0 / (c.x + c.y * d + c.z * d * d))', '1.0 / (c.x + c.y * d + c.z * d * d)'), 'lab.hint.noMinFatt'],
    [6, (s) => s.replace('transpose(inverse(mat3(u_modelView))) * nObject', 'inverse(mat3(u_modelView)) * nObject'), 'lab.hint.inverseNoTranspose'],
    [6, (s) => s.replace('(u_view * vec4(u_lightWorld[i], 1.0)).xyz', '(u_modelView * vec4(u_lightWorld[i], 1.0)).xyz'), 'lab.hint.lightByModelView'],
  ];
  for (const [stage, mutate, hint] of cases) {
    await openStage(page, stage);
    const code = mutate(stages[stage - 1].solution);
    expect(code).not.toBe(stages[stage - 1].solution);
    await type(page, code);
    await expect(page.locator('.lab-status'), hint).toHaveAttribute('data-passed', 'false');
    const selector = hint.split('|').map((h) => `.lab-hints [data-hint="${h}"]`).join(', ');
    await expect(page.locator(selector).first(), hint).toBeVisible();
  }
  // the stage that asks for reflect() refuses the lecture formula even though the image is right
  await openStage(page, 4);
  await type(page, stages[2].solution);
  await expect(page.locator('.lab-status')).toContainText('reflect');
});

test('a syntax error is shown at its line, and the main view keeps working', async ({ page }) => {
  await openStage(page, 2);
  const code = stages[1].solution.replace('vec3 L = normalize(u_lightPosition[i] - P);', 'vec3 L = normalize(u_lightPosition[i] - P)');
  const line = code.split('\n').findIndex((l) => l.includes('normalize(u_lightPosition[i] - P)')) + 1;
  await type(page, code);
  const problem = page.locator('.lab-problem').first();
  await expect(problem).toBeVisible();
  const reported = Number(await problem.getAttribute('data-line'));
  expect([line, line + 1]).toContain(reported); // the missing ';' is reported on its line or the next
  await expect(problem).toContainText('Syntaxfehler');
  await expect(page.locator(`.cm-error-line[data-error-line="${reported}"]`)).toHaveCount(1);
  // undeclared name: the right line and our explanation
  await type(page, stages[1].solution.replace('u_kd * max', 'u_kdd * max'));
  const l2 = stages[1].solution.split('\n').findIndex((l) => l.includes('u_kd * max')) + 1;
  await expect(page.locator('.lab-problem').first()).toHaveAttribute('data-line', String(l2));
  await expect(page.locator('.lab-problem').first()).toContainText('Unbekannter Name');
  // loops are refused before they reach the compiler
  await type(page, `${stages[1].solution}\nfloat spin() { float x = 0.0; for (int i = 0; i < 100000; i++) x += 1.0; return x; }`);
  await expect(page.locator('.lab-problem').first()).toContainText('„for“ ist hier nicht erlaubt');
  // the main 3D view still draws
  const frames = await page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number } } } } }).phongLab.view.renderer.stats.frames);
  await page.locator('[data-param="n-value"]').fill('9');
  await page.locator('[data-param="n-value"]').press('Enter');
  await settle(page);
  const after = await page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number }; readCanvas(): Uint8Array } } } }).phongLab.view.renderer);
  void after;
  const state = await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number }; readCanvas(): Uint8Array; lost: boolean } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    let lit = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] > 60) lit++;
    return { frames: r.stats.frames, lit, lost: r.lost };
  });
  expect(state.frames).toBeGreaterThan(frames);
  expect(state.lit).toBeGreaterThan(1000);
  expect(state.lost).toBe(false);
});

test('code per stage survives a reload, can be reset, and a corrupt stored entry is ignored with a notice', async ({ page }) => {
  await openStage(page, 2);
  const mine = `${stages[1].solution}\n// my note`;
  await type(page, mine);
  await page.reload();
  await settle(page);
  await openStage(page, 2);
  await expect(page.locator('.lab-editor .cm-content')).toContainText('// my note');
  await page.locator('.lab-tools [data-action="reset"]').click();
  await expect(page.locator('.lab-editor .cm-content')).not.toContainText('// my note');
  await page.evaluate(() => localStorage.setItem('phong-lab.shaderlab.v1', '{"version":1,"code":{"diffuse":42}}'));
  await page.reload();
  await expect(page.locator('.message-info')).toContainText('Shader-Code');
  await settle(page);
  await openStage(page, 2);
  await expect(page.locator('.lab-editor .cm-content')).toContainText('vec3 ambient()');
});

/** How far the top of a part of the page is from the top of the viewport (px). */
const topOf = (page: Page, id: string) => page.evaluate((id) => Math.abs(Math.round(document.getElementById(id)!.getBoundingClientRect().top)), id);

test('a link opens a stage, and a file can be imported', async ({ page }) => {
  await page.goto('/?stage=3#shader-lab');
  await settle(page);
  await expect(page.locator('.lab-stages [data-stage="3"]')).toHaveAttribute('aria-pressed', 'true');
  // the page opens at the lab, compiled, though the panels above it were built after the browser's own jump
  await expect.poll(() => topOf(page, 'shader-lab'), { timeout: 10_000 }).toBe(0);
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-neutral/);
  await page.locator('.lab-import input').setInputFiles({ name: 'mine.glsl', mimeType: 'text/plain', buffer: Buffer.from(stages[2].solution) });
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'true');
});

test('a lab loaded while its panel is off screen makes no context and compiles nothing until the panel comes near', async ({ page }) => {
  type Win = { phongLab: { shaderLab: { hasContext: boolean; compiles: number } | null; loadShaderLab(): Promise<unknown> } };
  const lab = () => page.evaluate(() => { const l = (window as unknown as Win).phongLab.shaderLab!; return { context: l.hasContext, compiles: l.compiles }; });
  await page.evaluate(() => (window as unknown as Win).phongLab.loadShaderLab());
  await nextFrames(page);
  await page.waitForTimeout(300);
  expect(await lab()).toEqual({ context: false, compiles: 0 });
  await page.locator('#shader-lab').scrollIntoViewIfNeeded();
  await expect.poll(lab, { timeout: 10_000 }).toEqual({ context: true, compiles: 1 });
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-neutral/);
});

test('the lab holds its WebGL context only while it is on screen: released when scrolled away, made again for the next compile', async ({ page }) => {
  type Win = { phongLab: { shaderLab: { hasContext: boolean; releaseDelayMs: number } | null; loadShaderLab(): Promise<unknown> } };
  await page.evaluate(() => (window as unknown as Win).phongLab.loadShaderLab());
  await page.locator('#shader-lab').scrollIntoViewIfNeeded();
  await openStage(page, 2);
  await type(page, stages[1].solution);
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'true');
  const has = () => page.evaluate(() => (window as unknown as Win).phongLab.shaderLab!.hasContext);
  expect(await has()).toBe(true);
  await page.evaluate(() => window.scrollTo(0, 0));
  await expect.poll(has, { timeout: 5000 }).toBe(false);
  // the images stay on the page without the context
  const drawn = await page.locator('.lab-images canvas[data-image="student"]').evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 30) lit++;
    return lit;
  });
  expect(drawn).toBeGreaterThan(1000);
  // back: a wrong answer is graded with a fresh context
  await page.locator('#shader-lab').scrollIntoViewIfNeeded();
  await type(page, stages[1].solution.replace('max(0.0, dot(N, L))', 'dot(N, L)'));
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'false');
  await expect(page.locator('.lab-hints [data-hint="lab.hint.noMaxDiffuse"]')).toBeVisible();
  expect(await has()).toBe(true);
});

test('after three failed attempts the solution is offered (at once in presenter mode); errors beyond 8 bits read "> 255"', async ({ page }) => {
  await openStage(page, 3);
  const solutionButton = page.locator('.lab-solution [data-action="solution"]');
  // a wrong formula far off the range: the metric says "> 255", not a huge number
  await type(page, stages[2].solution.replace('return diffuse + specular;', 'return (diffuse + specular) * 1.0e6;'));
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'false');
  await expect(page.locator('.lab-metrics')).toContainText('> 255/255');
  await expect(solutionButton).toHaveCount(0);
  await type(page, stages[2].solution.replace('max(0.0, NdotL)', 'NdotL'));
  await expect(solutionButton).toHaveCount(0);
  await type(page, stages[2].solution.replace('u_n)', '2.0)'));
  await expect(solutionButton).toBeVisible();
  await solutionButton.click();
  await expect(page.locator('.lab-solution-code')).toHaveText(stages[2].solution);
  await page.locator('.lab-solution [data-action="use-solution"]').click();
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'true');
  // another stage starts again at zero tries; the presenter sees the button at once
  await openStage(page, 4);
  await expect(solutionButton).toHaveCount(0);
  await page.locator('body').press('p');
  await expect(page.locator('body')).toHaveClass(/presenter/);
  // offered at once (the lab's panel itself is not yet a step of presenter mode, so it is not on screen)
  await expect(solutionButton).toHaveCount(1);
  await page.locator('body').press('p');
  await expect(solutionButton).toHaveCount(0);
});

test('a stage link opens that stage without an error and keeps the saved scene', async ({ page }) => {
  // a scene of one's own, kept in storage
  await page.locator('[data-param="n-value"]').fill('7');
  await page.locator('[data-param="n-value"]').press('Enter');
  await settle(page);
  // kept in the link and in localStorage together, once the debounce has passed
  await linkFollows(page);
  await page.goto('/?stage=3#shader-lab');
  await settle(page);
  await page.locator('.lab-editor .cm-editor').waitFor();
  await expect(page.locator('.lab-stages [data-stage="3"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('.message-error')).toHaveCount(0);
  expect(await page.evaluate(() => (window as unknown as { phongLab: { store: { state: { material: { n: number } } } } }).phongLab.store.state.material.n)).toBe(7);
  // the section links of the page work the same way
  await page.goto('/#exercise');
  await settle(page);
  await expect.poll(() => topOf(page, 'exercise'), { timeout: 10_000 }).toBe(0);
  await expect(page.locator('.message-error')).toHaveCount(0);
  expect(await page.evaluate(() => (window as unknown as { phongLab: { store: { state: { material: { n: number } } } } }).phongLab.store.state.material.n)).toBe(7);
});

test('after its context is lost and restored, the lab grades a correct shader as correct again (extensions enabled anew)', async ({ page }) => {
  await openStage(page, 2);
  await type(page, stages[1].solution);
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'true');
  const restored = await page.evaluate(async () => {
    const lab = await (window as unknown as { phongLab: { loadShaderLab(): Promise<{ lab: { gl: WebGL2RenderingContext; canvas: HTMLCanvasElement } | null }> } }).phongLab.loadShaderLab();
    const gl = lab.lab!.gl;
    const ext = gl.getExtension('WEBGL_lose_context')!;
    const back = new Promise<boolean>((res) => gl.canvas.addEventListener('webglcontextrestored', () => res(true), { once: true }));
    ext.loseContext();
    await new Promise((res) => setTimeout(res, 50));
    ext.restoreContext();
    return Promise.race([back, new Promise<boolean>((res) => setTimeout(() => res(false), 5000))]);
  });
  expect(restored).toBe(true);
  // the same lab object, its context restored: compile the correct code again
  await page.locator('.lab-tools [data-action="compile"]').click();
  await expect(page.locator('.lab-status')).toHaveAttribute('data-passed', 'true');
  expect(Number(await page.locator('.lab-metrics').getAttribute('data-max'))).toBeLessThanOrEqual(0.5);
});
