#version 330 core
// uMode 0: lit by GaitSym 2014's four directional lights (behaviour notes 5.4) with material
// ambient/diffuse/specular 0.2/0.8/0.3 × colour and shininess 20. 1: flat colour. 2: the
// floor with grid lines every uGridSpacing along the plane axes uGridU and uGridV.
in vec3 vWorld;
uniform vec4 uColour;
uniform int uMode;
uniform vec3 uEye;
uniform vec3 uLightDirection[4];
uniform vec3 uLightAmbient[4];
uniform vec3 uLightDiffuse[4];
uniform vec3 uLightSpecular[4];
uniform vec4 uGridColour;
uniform vec3 uGridU;
uniform vec3 uGridV;
uniform float uGridSpacing;
out vec4 fragColour;

vec3 lit(vec3 colour, vec3 n)
{
    vec3 toEye = normalize(uEye - vWorld);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        vec3 l = normalize(uLightDirection[i]);
        float diffuse = max(dot(n, l), 0.0);
        float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(l + toEye)), 0.0), 20.0) : 0.0;
        sum += uLightAmbient[i] * 0.2 * colour + uLightDiffuse[i] * 0.8 * colour * diffuse +
               uLightSpecular[i] * 0.3 * colour * specular;
    }
    return min(sum, vec3(1.0));
}

void main()
{
    if (uMode == 1) {
        fragColour = uColour;
        return;
    }
    vec3 n = normalize(cross(dFdx(vWorld), dFdy(vWorld)));
    if (dot(n, uEye - vWorld) < 0.0)
        n = -n;
    if (uMode == 2) {
        vec2 p = vec2(dot(vWorld, uGridU), dot(vWorld, uGridV)) / uGridSpacing;
        vec2 width = fwidth(p);
        vec2 d = abs(fract(p - 0.5) - 0.5) / max(width, vec2(1e-6));
        float line = 1.0 - min(min(d.x, d.y), 1.0);
        // Lines fade where they are closer together than a few pixels.
        line *= clamp(1.0 - (max(width.x, width.y) - 0.1) * 4.0, 0.0, 1.0);
        vec3 base = mix(uColour.rgb, uGridColour.rgb, line);
        // Half lit, half flat: the floor stays its own colour under the coloured lights.
        fragColour = vec4(0.5 * (lit(base, n) + base), uColour.a);
        return;
    }
    fragColour = vec4(lit(uColour.rgb, n), uColour.a);
}
