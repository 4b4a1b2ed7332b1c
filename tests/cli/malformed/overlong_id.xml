<!-- MALFORMED: a GEOM ID of 300 bytes, over the 256-byte ID limit (line 7). The first error must name line 7. -->
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10" ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0" TimeLimit="0.01" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" DistanceTravelledBodyID="Ball" FitnessType="DistanceTravelled"/>
<ENVIRONMENT Plane="0 0 1 0"/>
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="GGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGGG" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0" Radius="0.1"/>
<JOINT ID="Pin" Type="Hinge" Body1ID="Bal" Body2ID="World" HingeAnchor="World 0 0 1.5" HingeAxis="World 0 1 0"/>
</GAITSYMODE>
