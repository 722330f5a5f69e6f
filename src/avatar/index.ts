export { loadAvatar, morphsLoaded, parseGlb, bindScene, type LoadOptions } from './load.ts';
export { bindAvatar, type Avatar, type BindingReport, type NamingScheme } from './binding.ts';
export { detectScheme, profileFromScene } from './retarget.ts';
export { fbaAnimationClip, type AnimationClipOptions } from './animation-clip.ts';
