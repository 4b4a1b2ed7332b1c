<?xml version="1.0"?>
<!--
  GaitSym example: a passive dynamic walker with knees (GaitSym 2014 model format).

  Five rigid bodies - Pelvis, LeftThigh, RightThigh, LeftShank, RightShank - joined by
  hinge hips and hinge knees whose axes all lie along world Y, so the model moves in the
  X-Z (sagittal) plane. A FloatingHinge between the Pelvis and World (axis Y) stops it
  toppling sideways. Each knee has a stop at full extension so it cannot hyperextend.
  Each foot is a 0.1 m radius Sphere geom at the bottom of the shank, set 4 cm in front
  of the shank axis; the forward offset keeps the stance knee locked.
  Masses are in kg (49.6 kg in all; the 30 kg Pelvis stands in for the whole upper body).
  There are no muscles or drivers: the walker is completely passive.

  The ground is a plane tilted 3 degrees (normal 0.0523 0 0.9986), so downhill is +X.
  The model starts in mid-stance on its left leg, moving forward at about 0.6 m/s, with
  the right leg behind it and the right knee bent.

  What you should see: it walks down the slope by itself. Each swing leg bends at the
  knee, swings through, straightens against its knee stop and lands in front. The feet
  land one after the other about every 0.85 s: right at t = 0.64 s, left at 1.47 s,
  right at 2.33 s, left at 3.14 s, right at 4.01 s and left at 4.81 s, six steps in the
  5 s TimeLimit. Each knee bends by up to about 40 degrees in swing.
  The Pelvis moves forward all the time, from x = -0.09 m to about 3.44 m, and drops
  about 0.19 m as it goes down the slope.
  The run aborts if the Pelvis drops below z = 0.45 m, i.e. if the walker falls.

  Run it:  gaitsym -c walker.xml
  (the score is the final X of the Pelvis; add -on LeftFoot -on RightFoot to dump the feet)
-->
<GAITSYMODE>
  <IOCONTROL OldStyleInputs="false"/>
  <GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ERP="0.2" CFM="1e-10"
          ContactMaxCorrectingVel="0.5" ContactSurfaceLayer="0.0002" StepType="WorldStep"
          AllowInternalCollisions="false" AllowConnectedCollisions="false" BMR="0"
          TimeLimit="5" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
          FitnessType="DistanceTravelled" DistanceTravelledBodyID="Pelvis"
          Corrections="all"/>
  <!-- Ground: 3 degree slope through the origin, downhill towards +X. -->
  <ENVIRONMENT Plane="0.052300 0 0.998631 0"/>
  <!-- Bodies: the origin of each body is its centre of mass. -->
  <BODY ID="Pelvis" Mass="30" MOI="0.6 0.3 0.6 0 0 0" Density="-1"
        Position="World -0.086623 0.000000 0.896075" Quaternion="World 1 0 0 0"
        LinearVelocity="0.564213 0 0.054589" AngularVelocity="0 0.000000 0"
        PositionLowBound="-100 -100 0.45"/>
  <BODY ID="LeftThigh" Mass="7" MOI="0.145152 0.145152 0.0215152 0 0 0" Density="-1"
        Position="World -0.074281 0.100000 0.706476" Quaternion="World 0.999471921484 0 -0.032494278948 0"
        LinearVelocity="0.444765 0 0.046814" AngularVelocity="0 0.630000 0"/>
  <BODY ID="LeftShank" Mass="2.8" MOI="0.05103 0.05103 0.007903 0 0 0" Density="-1"
        Position="World -0.044403 0.100000 0.247448" Quaternion="World 0.999471921484 0 -0.032494278948 0"
        LinearVelocity="0.155577 0 0.027990" AngularVelocity="0 0.630000 0"/>
  <BODY ID="RightThigh" Mass="7" MOI="0.145152 0.145152 0.0215152 0 0 0" Density="-1"
        Position="World -0.118767 -0.100000 0.708814" Quaternion="World 0.996389674502 0 0.0848976828024 0"
        LinearVelocity="1.051091 0 -0.028987" AngularVelocity="0 -2.600000 0"/>
  <BODY ID="RightShank" Mass="2.8" MOI="0.05103 0.05103 0.007903 0 0 0" Density="-1"
        Position="World -0.289134 -0.100000 0.297551" Quaternion="World 0.94208580628 0 0.335371933241 0"
        LinearVelocity="1.531334 0 0.008301" AngularVelocity="0 1.200000 0"/>
  <!-- Joints. Hip angle: + is flexion. Knee angle: + is flexion, stop at 0 (straight). -->
  <JOINT ID="PelvisWorld" Type="FloatingHinge" Body1ID="Pelvis" Body2ID="World" FloatingHingeAxis="0 1 0"
         StartAngleReference="0" ParamLoStop="-20d" ParamHiStop="20d"/>
  <JOINT ID="LeftHip" Type="Hinge" Body1ID="Pelvis" Body2ID="LeftThigh"
         HingeAnchor="World -0.086623 0.100000 0.896075" HingeAxis="World 0 1 0"
         StartAngleReference="0.065000" ParamLoStop="-45d" ParamHiStop="120d"/>
  <JOINT ID="LeftKnee" Type="Hinge" Body1ID="LeftThigh" Body2ID="LeftShank"
         HingeAnchor="World -0.057393 0.100000 0.447025" HingeAxis="World 0 -1 0"
         StartAngleReference="0.000000" ParamLoStop="0" ParamHiStop="140d"/>
  <JOINT ID="RightHip" Type="Hinge" Body1ID="Pelvis" Body2ID="RightThigh"
         HingeAnchor="World -0.086623 -0.100000 0.896075" HingeAxis="World 0 1 0"
         StartAngleReference="-0.170000" ParamLoStop="-45d" ParamHiStop="120d"/>
  <JOINT ID="RightKnee" Type="Hinge" Body1ID="RightThigh" Body2ID="RightShank"
         HingeAnchor="World -0.162755 -0.100000 0.452562" HingeAxis="World 0 -1 0"
         StartAngleReference="0.514000" ParamLoStop="0" ParamHiStop="140d"/>
  <!-- Curved feet: contact spheres on the shanks. -->
  <GEOM ID="LeftFoot" Type="Sphere" BodyID="LeftShank" Radius="0.1"
        Position="LeftShank 0.040000 0 -0.150000" Quaternion="LeftShank 1 0 0 0" Mu="infinity" Bounce="0" ContactSoftERP="0.2" ContactSoftCFM="1e-9"/>
  <GEOM ID="RightFoot" Type="Sphere" BodyID="RightShank" Radius="0.1"
        Position="RightShank 0.040000 0 -0.150000" Quaternion="RightShank 1 0 0 0" Mu="infinity" Bounce="0" ContactSoftERP="0.2" ContactSoftCFM="1e-9"/>
  <INTERFACE TrackBodyID="Pelvis"/>
</GAITSYMODE>
