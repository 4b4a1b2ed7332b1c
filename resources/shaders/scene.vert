#version 330 core
// Every object of the scene: positions only; normals come from the fragment's derivatives
// (flat shading, as GaitSym 2014 drew).
layout(location = 0) in vec3 aPosition;
uniform mat4 uModel;
uniform mat4 uViewProjection;
out vec3 vWorld;
void main()
{
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    gl_Position = uViewProjection * world;
}
