// Honest status (issue 15): the page's copy of basinviz.classify.status's rule. When more than 1 % of the
// domain is unresolved (label -2) the page says so beside "done", with the likely cause and the setting to change.

import { fmtInt } from './util.js';

export const WARN_FRACTION = 0.01;

/**
 * The warning for a run, or null. `fractions`: label -> volume fraction (the progress message's);
 * `kind`: 'map' | 'flow' | 'field'; `attractors`: how many the catalog holds; `classifier`: settings typed in.
 */
export function unresolvedNotice({ fractions, kind, attractors, classifier = {} }) {
  const f = +((fractions || {})['-2'] || 0);
  if (!(f > WARN_FRACTION)) return null;
  const pct = (100 * f).toFixed(1);
  const unit = kind === 'flow' ? 'samples' : 'iterations';
  const now = (name) => (classifier[name] !== undefined ? `now ${classifier[name]}` : "now the system's default");
  const cause = attractors === 0
    ? 'No attractor was found at all: the orbits converge too slowly for the budget, or their attractors lie outside the classifier\'s grid box (the domain enlarged 2x about its centre).'
    : 'Likely cause: slowly converging orbits (weak damping, long transients) or an attractor the discovery did not accept.';
  const fixes = [`max_iter (${now('max_iter')})`, `check_every (${now('check_every')})`];
  if (kind === 'flow') fixes.push(`dt (${now('dt')}; a longer sample)`);
  return {
    fraction: f,
    short: `${pct} % unresolved`,
    text: `${pct} % of the domain is unresolved (label -2, drawn white): its orbits settled on no attractor within max_iter ${unit}. ${cause} `
      + `Raise ${fixes.join(', or ')} under "Classifier settings" and press Compute.`,
  };
}

/** The notebook widget's progress line (widget_page.js) from a 'progress' message (+ the widget's error, the
 *  catalog's size): never plain "done" for a model stopped short or more than 1 % unresolved.
 *  Returns {text, share in [0, 1], state: 'refining' | 'done' | 'warn' | 'stopped' | 'failed'}. */
export function progressLine(m, { error = '', attractors = null } = {}) {
  const lv = `level ${m.level ?? 0} / ${m.max_level ?? '–'}`, tri = `${fmtInt(m.triangles || 0)} triangles`;
  const share = Math.max(0, Math.min(1, m.done ? 1 : +m.work || 0));
  if (error) return { text: `${error} — ${lv}, ${tri} kept`, share, state: 'failed' };
  const un = unresolvedNotice({ fractions: m.fractions, kind: null, attractors });
  const warn = un ? ` · ${un.short}: raise max_iter or check_every (spec.with_settings(…))` : '';
  if (m.done) return { text: `done · ${lv} · ${tri}${warn}`, share: 1, state: un ? 'warn' : 'done' };
  if (m.stopped === 'budget' || m.stopped === 'view') {
    const why = m.stopped === 'budget'
      ? `stopped by the triangle budget (${fmtInt(m.budget || 0)})${m.next_level ? ` before level ${m.next_level}` : ''}`
      : 'stopped: the half facing the viewer is complete within the triangle budget';
    // as in the web app, a turned view refines on where the budget still allows (basinviz/widget.py)
    return { text: `${why} · ${lv} · ${tri} · turn the view to refine the side facing you${warn}`, share, state: 'stopped' };
  }
  if (m.stopped === 'user') return { text: `stopped (widget.stop()) · ${lv} · ${tri}`, share, state: 'stopped' };
  return { text: `refining ${lv} · ${tri} · ${Math.round(100 * share)} % of the work`, share, state: 'refining' };
}
