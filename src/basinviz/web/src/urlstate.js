// The URL fragment carries the view state so that a link reproduces it.
export function readState() {
  const h = location.hash.replace(/^#/, '');
  if (!h) return {};
  try {
    const p = new URLSearchParams(h);
    const s = p.get('s');
    return s ? JSON.parse(decodeURIComponent(atob(s))) : {};
  } catch (e) {
    console.info('ignoring malformed view state in the URL:', e.message);
    return {};
  }
}

export function writeState(obj) {
  const s = btoa(encodeURIComponent(JSON.stringify(obj)));
  history.replaceState(null, '', `${location.pathname}${location.search}#s=${s}`);
}
