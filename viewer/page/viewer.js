// A page's renderer, camera and scene: draws one frame of one run into a view of a given size.

import * as THREE from 'three';
import { placeCamera } from './cameras.js';
import { ModelScene } from './scene.js';

export class Viewer {
    /** `canvas`: the WebGL canvas (created when omitted); `pixelRatio`: 1 for pictures. */
    constructor(data, { canvas, pixelRatio = 1, background = 'white', range = null } = {}) {
        this.data = data;
        this.range = range; // [min, max] of every quantity's colour bar, instead of the data's
        this.model = new ModelScene(data);
        this.renderer = new THREE.WebGLRenderer({
            canvas,
            antialias: true,
            // the picture stays readable after the frame is drawn (drawImage, toDataURL)
            preserveDrawingBuffer: true,
        });
        this.renderer.setPixelRatio(pixelRatio);
        this.renderer.outputColorSpace = THREE.SRGBColorSpace;
        this.renderer.toneMapping = THREE.NoToneMapping;
        this.setBackground(background);
        this.camera = new THREE.PerspectiveCamera(30, 1, 0.001, 10);
        this.camera.add(this.model.light);
        this.model.scene.add(this.camera);
        // the framing of every view: the bodies at the first frame of the first run
        this.model.setFrame(data.runs[0], 0, 'none', 'classic');
        this.model.scene.updateMatrixWorld(true);
        this.bounds = this.model.boundingSphere();
    }

    setBackground(css) {
        const c = new THREE.Color();
        c.setStyle(css, THREE.SRGBColorSpace);
        this.model.scene.background = c;
        this.backgroundCss = css;
    }

    /** The camera at preset `name` for a view of aspect `aspect`. */
    usePreset(name, aspect) {
        placeCamera(this.camera, name, this.bounds, aspect);
    }

    /** Quantity `name` as the colour bar shows it: label, unit, min, max. */
    quantity(name) {
        const q = this.data.quantities[name];
        return this.range && q ? { ...q, min: this.range[0], max: this.range[1] } : q;
    }

    /** Draws `frame` of run `run` (an index) at `width` x `height` pixels. */
    render(run, frame, width, height, quantity, colormap) {
        this.renderer.setSize(width, height, false);
        this.model.setFrame(this.data.runs[run], frame, quantity, colormap, this.quantity(quantity));
        this.renderer.render(this.model.scene, this.camera);
        return this.renderer.domElement;
    }
}
