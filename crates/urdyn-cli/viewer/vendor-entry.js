// The parts of three.js the viewer uses, re-exported from one module (bundled by
// build-vendor.sh into assets/vendor/three-bundle.js).
export * from 'three';
export { OrbitControls } from 'three/addons/controls/OrbitControls.js';
export { STLLoader } from 'three/addons/loaders/STLLoader.js';
export { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
export { MTLLoader } from 'three/addons/loaders/MTLLoader.js';
export { ColladaLoader } from 'three/addons/loaders/ColladaLoader.js';
