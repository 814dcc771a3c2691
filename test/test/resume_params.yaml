# resume.test's agent hyper-parameters (rosparam load); test_resume_ros.cpp gives its gcp_train run the same
sac:
  hidden: [32, 32]
  batch_size: 32
