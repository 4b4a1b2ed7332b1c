<?xml version="1.0"?>
<!--
  GaitSym example: a muscle-driven two-legged hopper (GaitSym 2014 model format).

  The same five rigid bodies as walker.xml - Pelvis (30 kg, standing in for the upper
  body), LeftThigh, RightThigh, LeftShank, RightShank; 49.6 kg in all - with hinge hips
  and knees about world Y and a FloatingHinge Pelvis-World (axis Y) that keeps the model
  in the X-Z plane. The ground is FLAT (Plane 0 0 1 0). Each foot is a 0.1 m radius
  Sphere geom (LeftFoot / RightFoot) 0.15 m below the shank centre of mass.
  The two legs are identical and driven identically, so they move together.
  Joint stops: knee 0..140 deg (0 = straight); hip +5..37.6 deg of flexion (the narrow
  range keeps the legs under the body); pelvis pitch -5..+5 deg (the FloatingHinge acts
  as a sky-hook that only lets the trunk rock a little).

  Muscles: 8 MinettiAlexander muscles (no elasticity), 4 per side, all with
  ForcePerUnitArea 300000 Pa, FibreLength 0.1 m, VMaxFactor 12, ActivationK 0.17:
    HipExtensor  PCA 4e-3 m2, TwoPoint, behind the hip (pelvis to thigh)
    HipFlexor    PCA 4e-3 m2, TwoPoint, in front of the hip (pelvis to thigh)
    KneeExtensor PCA 5e-3 m2, CylinderWrap over a 0.06 m cylinder at the knee
                 (front of the thigh to front of the shank)
    KneeFlexor   PCA 1.5e-3 m2, TwoPoint, behind the knee (thigh to shank)
  Each muscle has a Cyclic driver (step changes, activations 0..1) with the same
  0.7457 s cycle in three phases: 0.1719 s settle (knee extensors low), 0.1968 s push
  (knee extensors fully on, hip extensors 0.70), 0.3770 s flight and landing (knee
  extensors almost off, knee flexors 0.15, hip flexors 0.93).

  The model starts at rest standing on both feet in a crouch (hips 12.2 deg flexed,
  knees 24.4 deg flexed, Pelvis at z = 0.882 m).

  What you should see: it sinks, pushes off and hops on both feet once per cycle. Both
  feet are off the ground (lowest point of each foot sphere more than 1 mm up) four
  times: at about t = 0.377-0.490 s, 1.121-1.227 s, 1.867-1.964 s and 2.527-2.583 s,
  with the feet rising up to 8-15 mm. It lands on its feet each time and does not fall:
  the Pelvis stays between z = 0.689 m and 0.882 m. It drifts BACKWARDS, so the score
  (final X of the Pelvis) is negative, about -0.66 m. After the fourth hop it lands in
  a deep crouch (Pelvis z = 0.689 m) and stays there, still, until the 3 s TimeLimit.
  The run aborts if the Pelvis drops below z = 0.45 m, i.e. if the hopper falls.

  Constraint softness: GLOBAL CFM is 1e-8 (not the stiffer 1e-10). The hopper is exactly
  symmetric and spends much of its run on rigid stops: the pelvis pitch stop (+-5 deg) and
  both hips' flexion stops (37.6 deg) act together, and the two hip stops are exact mirror
  images, so ODE's LCP meets redundant, exactly tied rows. With CFM 1e-10 a rounding-level
  change (the last bits of one cylinder-wrap tangent point) was enough to make ODE's Dantzig
  solver fail there ("LCP internal error, s <= 0") at t = 2.53 s. With CFM 1e-8 on every
  joint and stop row it makes the same four hops at the same times (the score moves by
  0.3%), with either rounding of the wrap and with any muscle's PCA changed by 1e-12 to 1e-5.

  Run it:  gaitsym -c hopper.xml
  (add -on LeftFoot -on RightFoot -on Pelvis to dump the feet and the pelvis)
-->
<GAITSYMODE>
  <IOCONTROL OldStyleInputs="false"/>
  <GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ERP="0.2" CFM="1e-8"
          ContactMaxCorrectingVel="0.5" ContactSurfaceLayer="0.0002" StepType="WorldStep"
          AllowInternalCollisions="false" AllowConnectedCollisions="false" BMR="0"
          TimeLimit="3" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
          FitnessType="DistanceTravelled" DistanceTravelledBodyID="Pelvis"
          Corrections="all"/>
  <ENVIRONMENT Plane="0 0 1 0"/>
  <BODY ID="Pelvis" Mass="30" MOI="0.6 0.3 0.6 0 0 0" Density="-1"
        Position="World -0.021090 0.000000 0.882005" Quaternion="World 1 0 0 0"
        LinearVelocity="0 0 0" AngularVelocity="0 0 0"
        PositionLowBound="-100 -100 0.45"/>
  <BODY ID="LeftThigh" Mass="7" MOI="0.145152 0.145152 0.0215152 0 0 0" Density="-1"
        Position="World 0.018981 0.100000 0.696279" Quaternion="World 0.994360776874 0 -0.106050202328 0"
        LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
  <BODY ID="LeftShank" Mass="2.8" MOI="0.05103 0.05103 0.007903 0 0 0" Density="-1"
        Position="World 0.031636 0.100000 0.246626" Quaternion="World 0.994360776874 0 0.106050202328 0"
        LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
  <BODY ID="RightThigh" Mass="7" MOI="0.145152 0.145152 0.0215152 0 0 0" Density="-1"
        Position="World 0.018981 -0.100000 0.696279" Quaternion="World 0.994360776874 0 -0.106050202328 0"
        LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
  <BODY ID="RightShank" Mass="2.8" MOI="0.05103 0.05103 0.007903 0 0 0" Density="-1"
        Position="World 0.031636 -0.100000 0.246626" Quaternion="World 0.994360776874 0 0.106050202328 0"
        LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
  <JOINT ID="PelvisWorld" Type="FloatingHinge" Body1ID="Pelvis" Body2ID="World" FloatingHingeAxis="0 1 0"
         StartAngleReference="0" ParamLoStop="-5d" ParamHiStop="5d"/>
  <JOINT ID="LeftHip" Type="Hinge" Body1ID="Pelvis" Body2ID="LeftThigh"
         HingeAnchor="World -0.021090 0.100000 0.882005" HingeAxis="World 0 1 0"
         StartAngleReference="0.212500" ParamLoStop="5d" ParamHiStop="37.6d"/>
  <JOINT ID="LeftKnee" Type="Hinge" Body1ID="LeftThigh" Body2ID="LeftShank"
         HingeAnchor="World 0.073817 0.100000 0.442127" HingeAxis="World 0 -1 0"
         StartAngleReference="0.425000" ParamLoStop="0" ParamHiStop="140d"/>
  <JOINT ID="RightHip" Type="Hinge" Body1ID="Pelvis" Body2ID="RightThigh"
         HingeAnchor="World -0.021090 -0.100000 0.882005" HingeAxis="World 0 1 0"
         StartAngleReference="0.212500" ParamLoStop="5d" ParamHiStop="37.6d"/>
  <JOINT ID="RightKnee" Type="Hinge" Body1ID="RightThigh" Body2ID="RightShank"
         HingeAnchor="World 0.073817 -0.100000 0.442127" HingeAxis="World 0 -1 0"
         StartAngleReference="0.425000" ParamLoStop="0" ParamHiStop="140d"/>
  <GEOM ID="LeftFoot" Type="Sphere" BodyID="LeftShank" Radius="0.1"
        Position="LeftShank 0.000000 0 -0.150000" Quaternion="LeftShank 1 0 0 0" Mu="infinity" Bounce="0" ContactSoftERP="0.2" ContactSoftCFM="1e-9"/>
  <GEOM ID="RightFoot" Type="Sphere" BodyID="RightShank" Radius="0.1"
        Position="RightShank 0.000000 0 -0.150000" Quaternion="RightShank 1 0 0 0" Mu="infinity" Bounce="0" ContactSoftERP="0.2" ContactSoftCFM="1e-9"/>
  <MUSCLE ID="LeftHipExtensor" Type="MinettiAlexander" PCA="0.004" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="TwoPoint"
          OriginBodyID="Pelvis" Origin="Pelvis -0.060 0.1 0.12" InsertionBodyID="LeftThigh" Insertion="LeftThigh -0.060 0 0.05"/>
  <MUSCLE ID="LeftHipFlexor" Type="MinettiAlexander" PCA="0.004" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="TwoPoint"
          OriginBodyID="Pelvis" Origin="Pelvis 0.060 0.1 0.12" InsertionBodyID="LeftThigh" Insertion="LeftThigh 0.060 0 0.05"/>
  <MUSCLE ID="LeftKneeExtensor" Type="MinettiAlexander" PCA="0.005" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="CylinderWrap"
          OriginBodyID="LeftThigh" Origin="LeftThigh 0.03 0 0.0" InsertionBodyID="LeftShank" Insertion="LeftShank 0.05 0 0.08"
          CylinderBodyID="LeftThigh" CylinderPosition="LeftThigh 0 0 -0.26" CylinderRadius="0.060" CylinderQuaternion="LeftThigh -90d 1 0 0"/>
  <MUSCLE ID="LeftKneeFlexor" Type="MinettiAlexander" PCA="0.0015" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="TwoPoint"
          OriginBodyID="LeftThigh" Origin="LeftThigh -0.04 0 -0.14" InsertionBodyID="LeftShank" Insertion="LeftShank -0.04 0 0.10"/>
  <MUSCLE ID="RightHipExtensor" Type="MinettiAlexander" PCA="0.004" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="TwoPoint"
          OriginBodyID="Pelvis" Origin="Pelvis -0.060 -0.1 0.12" InsertionBodyID="RightThigh" Insertion="RightThigh -0.060 0 0.05"/>
  <MUSCLE ID="RightHipFlexor" Type="MinettiAlexander" PCA="0.004" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="TwoPoint"
          OriginBodyID="Pelvis" Origin="Pelvis 0.060 -0.1 0.12" InsertionBodyID="RightThigh" Insertion="RightThigh 0.060 0 0.05"/>
  <MUSCLE ID="RightKneeExtensor" Type="MinettiAlexander" PCA="0.005" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="CylinderWrap"
          OriginBodyID="RightThigh" Origin="RightThigh 0.03 0 0.0" InsertionBodyID="RightShank" Insertion="RightShank 0.05 0 0.08"
          CylinderBodyID="RightThigh" CylinderPosition="RightThigh 0 0 -0.26" CylinderRadius="0.060" CylinderQuaternion="RightThigh -90d 1 0 0"/>
  <MUSCLE ID="RightKneeFlexor" Type="MinettiAlexander" PCA="0.0015" FibreLength="0.1" ForcePerUnitArea="300000"
          VMaxFactor="12" ActivationK="0.17" Strap="TwoPoint"
          OriginBodyID="RightThigh" Origin="RightThigh -0.04 0 -0.14" InsertionBodyID="RightShank" Insertion="RightShank -0.04 0 0.10"/>
  <DRIVER ID="LeftHipExtensorDriver" Type="Cyclic" TargetID="LeftHipExtensor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.000 0.1968 0.703 0.3770 0.458" DriverRange="0 1"/>
  <DRIVER ID="LeftHipFlexorDriver" Type="Cyclic" TargetID="LeftHipFlexor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.159 0.1968 0.382 0.3770 0.932" DriverRange="0 1"/>
  <DRIVER ID="LeftKneeExtensorDriver" Type="Cyclic" TargetID="LeftKneeExtensor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.110 0.1968 1.00 0.3770 0.027" DriverRange="0 1"/>
  <DRIVER ID="LeftKneeFlexorDriver" Type="Cyclic" TargetID="LeftKneeFlexor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.00 0.1968 0.00 0.3770 0.147" DriverRange="0 1"/>
  <DRIVER ID="RightHipExtensorDriver" Type="Cyclic" TargetID="RightHipExtensor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.000 0.1968 0.703 0.3770 0.458" DriverRange="0 1"/>
  <DRIVER ID="RightHipFlexorDriver" Type="Cyclic" TargetID="RightHipFlexor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.159 0.1968 0.382 0.3770 0.932" DriverRange="0 1"/>
  <DRIVER ID="RightKneeExtensorDriver" Type="Cyclic" TargetID="RightKneeExtensor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.110 0.1968 1.00 0.3770 0.027" DriverRange="0 1"/>
  <DRIVER ID="RightKneeFlexorDriver" Type="Cyclic" TargetID="RightKneeFlexor" LinearInterpolation="false"
          DurationValuePairs="0.1719 0.00 0.1968 0.00 0.3770 0.147" DriverRange="0 1"/>
  <INTERFACE TrackBodyID="Pelvis"/>
</GAITSYMODE>
