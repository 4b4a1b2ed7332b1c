<?xml version="1.0"?>
<GAITSYMODE>
<GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ERP="0.2" CFM="1e-10" ContactMaxCorrectingVel="0.5" ContactSurfaceLayer="0.0002" StepType="WorldStep" AllowInternalCollisions="false" AllowConnectedCollisions="false" BMR="0" TimeLimit="5" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" FitnessType="DistanceTravelled" DistanceTravelledBodyID="Pelvis"/>
<BODY ID="Pelvis" Mass="30" MOI="0.6 0.3 0.6 0 0 0" Density="-1" Position="World -0.086623 0.000000 0.896075" Quaternion="World 1 0 0 0" LinearVelocity="0.564213 0 0.054589" AngularVelocity="0 0.000000 0" PositionLowBound="-100 -100 0.45"/>
<BODY ID="LeftThigh" Mass="7" MOI="0.145152 0.145152 0.0215152 0 0 0" Density="-1" Position="World -0.074281 0.100000 0.706476" Quaternion="World 0.999471921484 0 -0.032494278948 0" LinearVelocity="0.444765 0 0.046814" AngularVelocity="0 0.630000 0"/>
<BODY ID="LeftShank" Mass="2.8" MOI="0.05103 0.05103 0.007903 0 0 0" Density="-1" Position="World -0.044403 0.100000 0.247448" Quaternion="World 0.999471921484 0 -0.032494278948 0" LinearVelocity="0.155577 0 0.027990" AngularVelocity="0 0.630000 0"/>
<BODY ID="RightThigh" Mass="7" MOI="0.145152 0.145152 0.0215152 0 0 0" Density="-1" Position="World -0.118767 -0.100000 0.708814" Quaternion="World 0.996389674502 0 0.0848976828024 1e308" LinearVelocity="1.051091 0 -0.028987" AngularVelocity="0 -2.600000 0"/>
<BODY ID="RightShank" Mass="2.8" MOI="0.05103 0.05103 0.007903 0 0 0" Density="-1" Position="World -0.289134 -0.100000 0.297551" Quaternion="World 0.94208580628 0 0.335371933241 0" LinearVelocity="1.531334 0 0.008301" AngularVelocity="0 1.200000 0"/>
<JOINT ID="PelvisWorld" Type="FloatingHinge" Body1ID="Pelvis" Body2ID="World" FloatingHingeAxis="0 1 0" StartAngleReference="0" ParamLoStop="-20d" ParamHiStop="20d"/>
<JOINT ID="LeftHip" Type="Hinge" Body1ID="Pelvis" Body2ID="LeftThigh" HingeAnchor="World -0.086623 0.100000 0.896075" HingeAxis="World 0 1 0" StartAngleReference="0.065000" ParamLoStop="-45d" ParamHiStop="120d"/>
<JOINT ID="LeftKnee" Type="Hinge" Body1ID="LeftThigh" Body2ID="LeftShank" HingeAnchor="World -0.057393 0.100000 0.447025" HingeAxis="World 0 -1 0" StartAngleReference="0.000000" ParamLoStop="0" ParamHiStop="140d"/>
<JOINT ID="RightHip" Type="Hinge" Body1ID="Pelvis" Body2ID="RightThigh" HingeAnchor="World -0.086623 -0.100000 0.896075" HingeAxis="World 0 1 0" StartAngleReference="-0.170000" ParamLoStop="-45d" ParamHiStop="120d"/>
<JOINT ID="RightKnee" Type="Hinge" Body1ID="RightThigh" Body2ID="RightShank" HingeAnchor="World -0.162755 -0.100000 0.452562" HingeAxis="World 0 -1 0" StartAngleReference="0.514000" ParamLoStop="0" ParamHiStop="140d"/>
<GEOM ID="LeftFoot" Type="Sphere" BodyID="LeftShank" Radius="0.1" Position="LeftShank 0.040000 0 -0.150000" Quaternion="LeftShank 1 0 0 0" Mu="infinity" Bounce="0" ContactSoftERP="0.2" ContactSoftCFM="1e-9"/>
</GAITSYMODE>
