// The security headers of a served page, for the dev server (serve.mjs) and
// the static site build (build-site.mjs, as a `_headers` file). The
// Content-Security-Policy is the page's own <meta> policy (for the
// calculator, www/index.html is its one copy) plus what only a header can
// carry: `frame-ancestors 'none'`, so no other origin can frame the page.

/**
 * The headers for a site whose index.html is `html` (or none).
 * @param {string | undefined} html
 */
export function securityHeaders(html) {
  const meta = html && /<meta http-equiv="Content-Security-Policy" content="([^"]+)">/.exec(html);
  return {
    'Content-Security-Policy': meta ? `${meta[1]}; frame-ancestors 'none'` : "frame-ancestors 'none'",
    'X-Frame-Options': 'DENY',
    'Referrer-Policy': 'no-referrer',
    'X-Content-Type-Options': 'nosniff',
  };
}

/** `headers` as a Netlify / Cloudflare Pages `_headers` file, for every path. */
export function headersFile(headers) {
  return `/*\n${Object.entries(headers).map(([k, v]) => `  ${k}: ${v}`).join('\n')}\n`;
}
