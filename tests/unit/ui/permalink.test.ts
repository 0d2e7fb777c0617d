import { describe, expect, it } from 'vitest';
import { decodeState, encodeState } from '../../../src/ui/permalink';
import { presetState } from '../../../src/ui/state';
import { t } from '../../../src/ui/i18n';

describe('permalinks', () => {
  it('round-trip the full state', () => {
    const s = presetState('shinyThree', null, 'en');
    s.lights[1].enabled = false;
    s.selectedLight = 2;
    s.render.shading = 'gouraud';
    s.render.axes = 'camera';
    s.point = { position: [0.1, 0.2, 0.3], normal: [0, 0, 1] };
    s.camera.eye = [1, 2, 3];
    s.lights[0].name = '<img src=x onerror=alert(1)>';
    s.task = 1234;
    const hash = encodeState(s);
    const d = decodeState(hash, null);
    expect(d && d.ok).toBe(true);
    if (!d || !d.ok) return;
    expect(d.task).toBe(1234);
    expect(d.state).toEqual(s);
  });

  it('answer null for an empty fragment', () => {
    expect(decodeState('', null)).toBeNull();
    expect(decodeState('#', null)).toBeNull();
  });

  it.each([
    ['#hello', /not a Phong Lab link/],
    ['#v2.abc', /version 2/],
    ['#v1.%%%', /characters that base64url does not use/],
    ['#v1.eyJ2IjoxLCJzY2VuZSI6', /damaged/],
    [`#v1.${'A'.repeat(100_001)}`, /too long/],
  ])('reject %s', (hash, message) => {
    const d = decodeState(hash, null);
    expect(d && !d.ok && d.error).toMatch(message);
  });

  it('names each way a link is damaged in the app\'s words, in both languages (no browser message)', () => {
    const b64 = (text: string | Uint8Array) => Buffer.from(text).toString('base64url');
    const cases: Array<[string, string]> = [
      ['#v1.ab$c', 'link.damagedBase64'],
      ['#v1.abcde', 'link.damagedBase64'], // a length of 4k + 1 is no base64
      [`#v1.${b64(new Uint8Array([0xff, 0xfe, 0x41]))}`, 'link.damagedUtf8'],
      [`#v1.${b64('{"v":1,"scene":')}`, 'link.damagedJson'],
    ];
    for (const [hash, key] of cases) {
      const d = decodeState(hash, null);
      if (!d || d.ok) throw new Error(`${hash} was accepted`);
      expect(d.problem.key, hash).toBe(key);
      expect(d.error).toBe(t('en', d.problem.key, d.problem.vars));
      const de = t('de', d.problem.key, d.problem.vars);
      expect(de).toMatch(/beschädigt/);
      expect(de).not.toMatch(/JSON\.parse|Unexpected|atob|TextDecoder|InvalidCharacter/);
    }
  });

  it('refuses a link whose n lies between 0 and 1, in both languages', () => {
    const s = presetState('sphere', null, 'de');
    s.material.n = 0.5;
    const d = decodeState(encodeState(s), null);
    if (!d || d.ok) throw new Error('accepted');
    expect(d.problem.key).toBe('link.scene');
    expect(d.error).toMatch(/material\.n: must be 0 or at least 1/);
    expect(t('de', d.problem.key, d.problem.vars)).toMatch(/^die Szene im Link ist ungültig: material\.n/);
  });

  it('reject tampered content: huge numbers, script text, unknown fields, a bad scene', () => {
    const s = presetState('sphere', null, 'de');
    const tamper = (f: (o: Record<string, unknown>) => void) => {
      const hash = encodeState(s, 'lecture');
      const json = JSON.parse(Buffer.from(hash.slice(4).replace(/-/g, '+').replace(/_/g, '/'), 'base64').toString('utf8'));
      f(json);
      return `#v1.${Buffer.from(JSON.stringify(json)).toString('base64url')}`;
    };
    const cases: Array<[(o: Record<string, unknown>) => void, RegExp]> = [
      [(o) => { (o.scene as { material: { n: number } }).material.n = 1e300; }, /material\.n/],
      [(o) => { o.lang = '<script>alert(1)</script>'; }, /language/],
      [(o) => { o.extra = 1; }, /unknown fields/],
      [(o) => { o.mesh = 'obj'; }, /mesh/],
      [(o) => { o.selectedLight = 7; }, /selected light/],
      [(o) => { o.task = -1; }, /exercise/],
      [(o) => { (o.render as Record<string, unknown>).shading = 'toon'; }, /render\.shading/],
      [(o) => { o.enabled = [true, true]; }, /enabled/],
      [(o) => { o.transform = { translate: [0, 0, 0], rotate: [0, 0, 0], scale: [3, 1, 1] }; }, /does not match/],
      [(o) => { (o.scene as { camera: { eye: number[] } }).camera.eye = [0, 0, 0]; }, /camera/],
      // names of Object.prototype's members are no render settings (an `in` test would let them through)
      ...(['constructor', 'toString', 'hasOwnProperty', 'valueOf'] as const).map((k): [(o: Record<string, unknown>) => void, RegExp] => [(o) => { (o.render as Record<string, unknown>)[k] = 'x'; }, /render settings have unknown fields/]),
      [(o) => { o['a\u001b[31mb\nc'] = 1; }, /unknown fields: "a\\x1b\[31mb\\nc"/],
    ];
    for (const [f, re] of cases) {
      const d = decodeState(tamper(f), null);
      expect(d && !d.ok && d.error).toMatch(re);
    }
    // a __proto__ key in the render settings (JSON.parse makes it an own key) is refused, and pollutes nothing
    const hash = encodeState(s, 'lecture');
    const text = Buffer.from(hash.slice(4), 'base64url').toString('utf8').replace('"render":{', '"render":{"__proto__":{"polluted":1},');
    const d = decodeState(`#v1.${Buffer.from(text).toString('base64url')}`, null);
    expect(d && !d.ok && d.error).toMatch(/render settings have unknown fields/);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});
