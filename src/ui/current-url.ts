// The page's address with some parameters changed: for links to the same view in another state,
// without loading the share dialog that also uses it.
import { applyChanges, type ParamChanges } from './url-state';

/** The page's address with `changes` applied (null removes a parameter). */
export function currentUrl(changes: ParamChanges = {}): string {
  const url = new URL(location.href);
  applyChanges(url.searchParams, changes);
  return url.href;
}
