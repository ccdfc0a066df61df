// Camera presets, as directions in ground from the target to the camera and the screen's up.
// The shipped hand models use the Lee et al. frame: x radial (toward the thumb), y proximal (the
// fingers point along -y), z dorsal (the back of the hand, where the exoskeleton sits).
//   fig2b  the assembled model (paper Fig. 2b): from the dorsal, radial and distal side
//   fig12  the finger's flexion plane (paper Fig. 12): from the radial side, a little dorsal
//   top    from the dorsal side, fingers up
//   side   from the radial side, along the flexion axes

import * as THREE from 'three';

export const PRESETS = {
    fig2b: { direction: [0.75, -0.3, 0.6], up: [0, 0, 1], fit: 0.85 },
    fig12: { direction: [1, 0.1, 0.25], up: [0, 0, 1], fit: 0.68 },
    top: { direction: [0, 0, 1], up: [0, -1, 0], fit: 1.0 },
    side: { direction: [1, 0, 0], up: [0, 0, 1], fit: 1.0 },
};

export const FOV = 30; // degrees, vertical

/** Points `camera` (a PerspectiveCamera) at `sphere` (the bodies' bounds) as `preset` says. */
export function placeCamera(camera, preset, sphere, aspect) {
    const p = PRESETS[preset];
    const d = new THREE.Vector3(...p.direction).normalize();
    camera.fov = FOV;
    camera.aspect = aspect;
    // far enough that the sphere fits the narrower of the two angles of view
    const half = THREE.MathUtils.degToRad(FOV / 2);
    const narrow = aspect < 1 ? Math.atan(Math.tan(half) * aspect) : half;
    const distance = (p.fit * sphere.radius) / Math.sin(narrow);
    camera.position.copy(sphere.center).addScaledVector(d, distance);
    camera.up.set(...p.up);
    camera.near = distance / 100;
    camera.far = distance * 100;
    camera.lookAt(sphere.center);
    camera.updateProjectionMatrix();
}
