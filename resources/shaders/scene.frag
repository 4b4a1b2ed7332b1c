#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// uMode 0: lit by up to four directional lights with the material's ambient, diffuse and
// specular shares of the colour (GaitSym 2014: its four lights, 0.2/0.8/0.3 and shininess 20);
// flat-shaded from the fragment's derivatives, or smooth from the interpolated normal.
// 1: flat colour. 2: the floor with grid lines every uGridSpacing along the plane axes uGridU
// and uGridV, fading with distance from uFadeCentre. 3: the sky, from uSkyHorizon at the
// horizon to uSkyZenith overhead. 4: the floor in the first light's shadow (geometry
// flattened onto the floor, so that its derivatives give the floor's normal).
in vec3 vWorld;
in vec3 vNormal;
uniform vec4 uColour;
uniform int uMode;
uniform bool uSmooth;
uniform vec3 uEye;
uniform vec3 uUp;
uniform int uLightCount;
uniform vec3 uLightDirection[4];
uniform vec3 uLightAmbient[4];
uniform vec3 uLightDiffuse[4];
uniform vec3 uLightSpecular[4];
uniform vec4 uMaterial; // ambient, diffuse, specular, shininess
uniform float uShadowStrength;
uniform vec4 uGridColour;
uniform vec3 uGridU;
uniform vec3 uGridV;
uniform float uGridSpacing;
uniform vec3 uFadeCentre;
uniform vec2 uFade; // grid fade start and end distance; end 0: no fading
uniform bool uSky;
uniform vec3 uSkyHorizon;
uniform vec3 uSkyZenith;
out vec4 fragColour;

// keyLight scales the first light's diffuse and specular (1 lit, less in its shadow).
vec3 lit(vec3 colour, vec3 n, float keyLight)
{
    vec3 toEye = normalize(uEye - vWorld);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 l = normalize(uLightDirection[i]);
        float diffuse = max(dot(n, l), 0.0);
        float specular = diffuse > 0.0 && uMaterial.z > 0.0
                             ? pow(max(dot(n, normalize(l + toEye)), 0.0), uMaterial.w)
                             : 0.0;
        float direct = i == 0 ? keyLight : 1.0;
        sum += uLightAmbient[i] * uMaterial.x * colour +
               direct * (uLightDiffuse[i] * uMaterial.y * colour * diffuse +
                         uLightSpecular[i] * uMaterial.z * colour * specular);
    }
    return min(sum, vec3(1.0));
}

vec3 floorColour(vec3 n, float keyLight)
{
    vec2 p = vec2(dot(vWorld, uGridU), dot(vWorld, uGridV)) / uGridSpacing;
    vec2 width = fwidth(p);
    vec2 d = abs(fract(p - 0.5) - 0.5) / max(width, vec2(1e-6));
    float line = 1.0 - min(min(d.x, d.y), 1.0);
    // Lines fade where they are closer together than a few pixels, and far away.
    line *= clamp(1.0 - (max(width.x, width.y) - 0.1) * 4.0, 0.0, 1.0);
    float far = 0.0;
    if (uFade.y > 0.0) {
        far = smoothstep(uFade.x, uFade.y, distance(vWorld, uFadeCentre));
        line *= 1.0 - far;
    }
    vec3 base = mix(uColour.rgb, uGridColour.rgb, line);
    // Half lit, half flat: the floor stays its own colour under the coloured lights.
    vec3 colour = 0.5 * (lit(base, n, keyLight) + base);
    // With a sky, the far floor melts into its horizon.
    return uSky ? mix(colour, uSkyHorizon, far) : colour;
}

void main()
{
    if (uMode == 1) {
        fragColour = uColour;
        return;
    }
    if (uMode == 3) {
        float h = dot(normalize(vWorld - uEye), uUp);
        vec3 colour = h >= 0.0 ? mix(uSkyHorizon, uSkyZenith, sqrt(h))
                               : mix(uSkyHorizon, 0.8 * uSkyHorizon, sqrt(-h));
        fragColour = vec4(colour, 1.0);
        return;
    }
    vec3 n;
    if (uSmooth && uMode == 0) {
        n = normalize(vNormal);
        if (!gl_FrontFacing)
            n = -n;
    } else {
        n = normalize(cross(dFdx(vWorld), dFdy(vWorld)));
        if (dot(n, uEye - vWorld) < 0.0)
            n = -n;
    }
    if (uMode == 2 || uMode == 4) {
        fragColour = vec4(floorColour(n, uMode == 4 ? 1.0 - uShadowStrength : 1.0), uColour.a);
        return;
    }
    fragColour = vec4(lit(uColour.rgb, n, 1.0), uColour.a);
}
