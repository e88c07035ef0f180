// Honest status (issue 15): the page's copy of basinviz.classify.status's rule. When more than 1 % of the
// domain is unresolved (label -2) the page says so beside "done", with the likely cause and the setting to change.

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
