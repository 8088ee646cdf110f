import type { MountView } from './view-contract';
import { renderWelcome } from './home';

export const mountWelcomeView: MountView = (container, { lang }) => ({
  dispose: renderWelcome(container, lang),
});
