import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { contentSecurityPolicy } from '../../vite.config';

// The header recipes for static hosts must send exactly the policy the meta tag carries.
describe('header recipes in public/', () => {
  const read = (name: string) => readFileSync(new URL(`../../public/${name}`, import.meta.url), 'utf8');

  it('Netlify / Cloudflare Pages _headers sends the same policy', () => {
    const line = read('_headers').split('\n').find((l) => l.trim().startsWith('Content-Security-Policy:'));
    expect(line?.trim().slice('Content-Security-Policy:'.length).trim()).toBe(contentSecurityPolicy);
  });

  it('Apache .htaccess sends the same policy', () => {
    const m = /Header set Content-Security-Policy "([^"]*)"/.exec(read('.htaccess'));
    expect(m?.[1]).toBe(contentSecurityPolicy);
  });

  it('the policy allows no eval and no script from elsewhere', () => {
    expect(contentSecurityPolicy).toContain("script-src 'self'");
    expect(contentSecurityPolicy).not.toContain('unsafe-eval');
    expect(contentSecurityPolicy).not.toMatch(/script-src[^;]*unsafe-inline/);
  });
});
