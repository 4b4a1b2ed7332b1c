#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Every object of the scene. Positions and normals (smooth shading); uMode 3 is the sky, a
// quad placed by uModel in normalised device coordinates and pushed to the far plane, whose
// vWorld is the far-plane point behind each corner.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProjection;
uniform mat4 uInverseViewProjection;
uniform int uMode;
out vec3 vWorld;
out vec3 vNormal;
void main()
{
    if (uMode == 3) {
        vec2 ndc = (uModel * vec4(aPosition, 1.0)).xy;
        vec4 far = uInverseViewProjection * vec4(ndc, 1.0, 1.0);
        vWorld = far.xyz / far.w;
        vNormal = vec3(0.0);
        gl_Position = vec4(ndc, 1.0, 1.0);
        return;
    }
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProjection * world;
}
