/* stripes: hard-edged stripes along s, with no antialiasing of its own, so that the renderer's
   ShadingRate and PixelSamples alone decide how well the high frequencies are resolved
   (the ladder's hard case for shading aliasing). */
surface stripes(float Ka = 0.2, Kd = 0.8, frequency = 60;
                color stripecolor = color(0.05, 0.05, 0.3);) {
  normal Nf = faceforward(normalize(N), I);
  float x = mod(s * frequency, 1);
  color base = mix(Cs, stripecolor, step(0.5, x));
  Oi = Os;
  Ci = Os * base * (Ka * ambient() + Kd * diffuse(Nf));
}
